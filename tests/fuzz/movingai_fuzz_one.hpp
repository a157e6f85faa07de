// The body of the Moving AI parser fuzz target, shared by the libFuzzer entry point
// (fuzz_movingai.cpp) and the GoogleTest suite, which replays the kept crash inputs
// (tests/data/fuzz/movingai/) under every compiler, sanitizers included.
//
// Every input goes through both parsers. A parser may accept the input or reject it with
// ParseError; anything else (another exception, a crash, a sanitizer report, a broken
// invariant below) is a finding and aborts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>

#include "acoga/error.hpp"
#include "acoga/grid.hpp"
#include "acoga/io/movingai.hpp"

namespace acoga::fuzz {

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

inline void check_map(const std::string& text) {
  Grid g;
  try {
    g = io::parse_map(text, "fuzz.map");
  } catch (const ParseError& e) {
    // The message must name the file and a line: "fuzz.map:N: ...".
    if (std::string(e.what()).rfind("fuzz.map:", 0) != 0 || e.line() < 1) finding("map error without file:line");
    return;
  }
  if (g.width() <= 0 || g.height() <= 0 || static_cast<std::int64_t>(g.size()) > max_grid_cells)
    finding("accepted map has an impossible size");
  if (g.size() != g.width() * g.height()) finding("accepted map's cell count is not width * height");
  if (g.obstacle_count() < 0 || g.obstacle_count() > g.size()) finding("obstacle count out of range");
  // What we write we must read back as the same grid.
  if (!(io::parse_map(io::format_map(g), "fuzz.map") == g)) finding("map does not survive a write and read");
}

inline void check_scenarios(const std::string& text) {
  std::istringstream in(text);
  std::vector<io::Scenario> scen;
  try {
    scen = io::parse_scenarios(in, "fuzz.scen");
  } catch (const ParseError& e) {
    if (std::string(e.what()).rfind("fuzz.scen:", 0) != 0 || e.line() < 1) finding("scen error without file:line");
    return;
  }
  long previous_line = 0;
  for (const auto& s : scen) {
    if (s.line <= previous_line) finding("scenario line numbers do not increase");
    previous_line = s.line;
    if (!(s.optimal_length >= 0)) finding("negative or NaN optimal length accepted");
    // Coordinates were checked against the scenario's own map size, so the cells exist. Only
    // small maps are built here, to keep each run fast.
    if (std::int64_t{s.map_width} * s.map_height <= 4096) {
      const Grid g(s.map_width, s.map_height);
      const Cell a = s.start_cell(g), b = s.goal_cell(g);
      if (!g.contains(a) || !g.contains(b)) finding("scenario cell off its map");
    }
  }
}

inline int fuzz_one(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_map(text);
    check_scenarios(text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

}  // namespace acoga::fuzz
