# The libFuzzer target for the Moving AI parsers. Needs clang with its runtime (Debian: clang and
# libclang-rt-<version>-dev); the top CMakeLists adds this folder only when the compiler is
# clang or ACOGA_FUZZ is ON. ASan and UBSan run alongside so that a memory or UB error is a
# finding too.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
check_cxx_source_compiles(
  "#include <cstdint>
   #include <cstddef>
   extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
  ACOGA_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)

if(NOT ACOGA_HAVE_LIBFUZZER)
  if(ACOGA_FUZZ)
    message(FATAL_ERROR "ACOGA_FUZZ is ON but ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer "
                        "(use clang++ and install libclang-rt-dev)")
  endif()
  message(STATUS "acoga: no libFuzzer with this compiler; the fuzz target is not built")
  return()
endif()

set(_acoga_fuzz_sanitizers "fuzzer,address,undefined")
add_executable(fuzz_movingai fuzz_movingai.cpp)
target_link_libraries(fuzz_movingai PRIVATE acoga)
target_compile_options(fuzz_movingai PRIVATE -g -O1 -fno-omit-frame-pointer
                       -fsanitize=${_acoga_fuzz_sanitizers} -fno-sanitize-recover=all)
target_link_options(fuzz_movingai PRIVATE -fsanitize=${_acoga_fuzz_sanitizers})
