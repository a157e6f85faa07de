// libFuzzer entry point for the Moving AI .map and .scen parsers. Built by tests/fuzz/CMakeLists.txt
// with clang (-fsanitize=fuzzer,address,undefined); bench/README.md says how to run it.
#include "movingai_fuzz_one.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return acoga::fuzz::fuzz_one(data, size);
}
