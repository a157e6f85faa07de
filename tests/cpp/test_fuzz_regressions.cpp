// Replays the inputs the Moving AI parser fuzz target (tests/fuzz/) once failed on, and a few
// hand-made hostile ones, through the fuzz target's own body: under every compiler and under
// the sanitizer build, each must parse or be rejected with a ParseError, nothing else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../fuzz/movingai_fuzz_one.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> regression_inputs() {
  std::vector<fs::path> out;
  const fs::path dir = acoga::test::repo_path("tests/data/fuzz/movingai");
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(FuzzRegressions, KeptInputsParseOrFailCleanly) {
  const auto inputs = regression_inputs();
  ASSERT_FALSE(inputs.empty()) << "no inputs in tests/data/fuzz/movingai";
  for (const auto& p : inputs) {
    SCOPED_TRACE(p.string());
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(acoga::fuzz::fuzz_one(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
  }
}

TEST(FuzzRegressions, RealBenchmarkFilesPassTheFuzzChecks) {
  // The fuzz run's seeds: every real .map and .scen must parse and survive the invariants.
  for (const auto& e : fs::recursive_directory_iterator(acoga::test::repo_path("maps/benchmarks/movingai"))) {
    if (!e.is_regular_file()) continue;
    SCOPED_TRACE(e.path().string());
    std::ifstream in(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (e.path().extension() == ".map") {
      EXPECT_NO_THROW(acoga::io::parse_map(bytes, e.path().string()));
    } else {
      std::istringstream s(bytes);
      EXPECT_NO_THROW(acoga::io::parse_scenarios(s, e.path().string()));
    }
    acoga::fuzz::fuzz_one(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
}
