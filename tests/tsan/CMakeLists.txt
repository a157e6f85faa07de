# The extension acoga._core built by plain CMake (ACOGA_PYTHON_MODULE=ON), for running the Python
# threads exercise (plan_many_threads.py) under ThreadSanitizer; `pip install .` builds the real one.
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
file(GLOB _acoga_binding_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/cpp/bindings/*.cpp")
pybind11_add_module(_core MODULE ${_acoga_binding_sources})
target_link_libraries(_core PRIVATE acoga)
target_compile_definitions(_core PRIVATE ACOGA_VERSION_INFO="${PROJECT_VERSION}")
pybind11_add_module(tsan_canary MODULE canary.cpp)
