cmake_minimum_required(VERSION 3.18)

# The version has one home: cpp/include/acoga/version.hpp (pyproject reads it too).
file(STRINGS cpp/include/acoga/version.hpp _acoga_version_line REGEX "version = \"[0-9.]+\"")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" ACOGA_VERSION "${_acoga_version_line}")
project(acoga VERSION ${ACOGA_VERSION} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Eigen comes from the PyPI package cmeel-eigen, which installs its CMake config under
# <site-packages>/cmeel.prefix. find_package does not look there by itself, so hint it for every
# prefix we are given (scikit-build-core passes the build environment's site-packages) and, for
# plain CMake builds, for the site-packages of the Python on PATH.
set(_acoga_hints "")
foreach(_prefix IN LISTS CMAKE_PREFIX_PATH)
  list(APPEND _acoga_hints "${_prefix}/cmeel.prefix")
endforeach()
if(NOT SKBUILD)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    execute_process(
      COMMAND "${Python3_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_paths()['purelib'])"
      OUTPUT_VARIABLE _acoga_purelib OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_acoga_purelib)
      list(APPEND _acoga_hints "${_acoga_purelib}/cmeel.prefix")
    endif()
  endif()
endif()
find_package(Eigen3 3.3 CONFIG HINTS ${_acoga_hints})
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen 3 not found. Install it with `python -m pip install cmeel-eigen` "
                      "(or pass -DCMAKE_PREFIX_PATH=<an Eigen install prefix>).")
endif()

find_package(Threads REQUIRED)
add_library(acoga INTERFACE)
add_library(acoga::acoga ALIAS acoga)
target_include_directories(acoga INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/cpp/include")
target_link_libraries(acoga INTERFACE Eigen3::Eigen Threads::Threads)
target_compile_features(acoga INTERFACE cxx_std_17)

if(SKBUILD)
  # The Python wheel: the extension module and acoga-bench.
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB _acoga_binding_sources CONFIGURE_DEPENDS cpp/bindings/*.cpp)
  pybind11_add_module(_core MODULE ${_acoga_binding_sources})
  target_link_libraries(_core PRIVATE acoga)
  target_compile_definitions(_core PRIVATE ACOGA_VERSION_INFO="${PROJECT_VERSION}")
  install(TARGETS _core DESTINATION acoga)
  # The thesis's maps and numbers travel with the package, so that `acoga reproduce` runs anywhere.
  file(GLOB _acoga_thesis_maps CONFIGURE_DEPENDS maps/map*.map)
  install(FILES ${_acoga_thesis_maps} maps/thesis.toml maps/thesis_tables.csv DESTINATION acoga/thesis)
  # acoga-bench, which the docs use, goes where pip puts console scripts (the venv's bin/).
  add_subdirectory(bench)
  install(TARGETS acoga-bench DESTINATION "${SKBUILD_SCRIPTS_DIR}")
else()
  # Plain CMake: the benchmark CLI and the C++ tests.
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    add_compile_options(-Wall -Wextra -Wpedantic)
  endif()
  option(ACOGA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
  if(ACOGA_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
  endif()
  # ThreadSanitizer cannot be combined with ASan; tests/run_all.sh builds it apart (build/tsan).
  option(ACOGA_TSAN "Build with ThreadSanitizer" OFF)
  if(ACOGA_TSAN)
    if(ACOGA_SANITIZE)
      message(FATAL_ERROR "ACOGA_TSAN and ACOGA_SANITIZE cannot be combined (TSan excludes ASan)")
    endif()
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
  endif()
  # The extension too, with the flags above: for the Python threads exercise under TSan.
  option(ACOGA_PYTHON_MODULE "Also build acoga._core and the TSan canary module (tests/tsan)" OFF)
  if(ACOGA_PYTHON_MODULE)
    add_subdirectory(tests/tsan)
  endif()
  add_subdirectory(bench)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests/cpp)
  endif()
  # The libFuzzer target for the file parsers (tests/fuzz): with clang by default, or forced.
  option(ACOGA_FUZZ "Build the libFuzzer targets (needs clang and its runtime)" OFF)
  if(ACOGA_FUZZ OR CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_subdirectory(tests/fuzz)
  endif()
endif()
