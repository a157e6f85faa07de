#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "acoga/grid.hpp"
#include "acoga/io/movingai.hpp"
#include "acoga/params.hpp"

namespace acoga::test {

// The repository's root: ACOGA_SOURCE_DIR from the environment (ctest sets it), or else the
// first directory from the working one up that holds maps/thesis.toml (the binary run by hand
// from a build folder inside the repository). Not a compile-time path, so that the objects of
// two clones are the same and a compiler cache serves both (tests/run_all.sh).
inline const std::string& source_dir() {
  static const std::string dir = [] {
    if (const char* env = std::getenv("ACOGA_SOURCE_DIR"); env && *env) return std::string(env);
    for (std::filesystem::path p = std::filesystem::current_path();; p = p.parent_path()) {
      if (std::filesystem::exists(p / "maps" / "thesis.toml")) return p.string();
      if (p == p.parent_path()) {
        std::fprintf(stderr, "acoga tests: no maps/thesis.toml above %s; set ACOGA_SOURCE_DIR to the repository\n",
                     std::filesystem::current_path().string().c_str());
        return std::string(".");
      }
    }
  }();
  return dir;
}

inline std::string repo_path(const std::string& rel) { return source_dir() + "/" + rel; }

// Small runs for tests: a colony of `ants` (and a GA population as large) for `iterations`,
// GA-ACA's GA phase `generations` long, every one of them run (no stall limit); the rest the
// defaults.
inline Params quick_params(int ants, int iterations, int generations) {
  Params p;
  p.ants = p.population = ants;
  p.iterations = iterations;
  p.generations = generations;
  p.stall = 0;
  return p;
}

// Seeds 0 .. n-1.
inline std::vector<std::uint64_t> seeds(int n) {
  std::vector<std::uint64_t> s;
  for (int i = 0; i < n; ++i) s.push_back(static_cast<std::uint64_t>(i));
  return s;
}

// A w x h grid with each cell blocked with probability `density`, from a seeded engine.
inline Grid random_grid(int w, int h, double density, std::mt19937_64& rng) {
  std::bernoulli_distribution blocked(density);
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(w * h));
  for (auto& c : cells) c = blocked(rng);
  return Grid(w, h, cells);
}

// A grid from rows drawn top row first, '#' or '@' blocked, anything else free.
inline Grid drawn(std::initializer_list<const char*> rows_top_first) {
  std::string text = "type octile\nheight " + std::to_string(rows_top_first.size()) + "\nwidth " +
                     std::to_string(std::string(*rows_top_first.begin()).size()) + "\nmap\n";
  for (const char* r : rows_top_first) {
    std::string row(r);
    for (char& ch : row) ch = (ch == '#' || ch == '@') ? '@' : '.';
    text += row + "\n";
  }
  return io::parse_map(text, "<drawn>");
}

// The message of the ParseError that parsing `text` as a map (scenario file) named `source`
// throws, or "" when it parses.
inline std::string map_error(const std::string& text, const std::string& source) {
  try {
    io::parse_map(text, source);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

inline std::string scen_error(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  try {
    io::parse_scenarios(in, source);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

// The message of the InvalidArgument that f() throws, or "" when it throws none.
template <class F>
std::string refusal_of(F&& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

// A path written in the thesis's serials (1-based), as cell indices.
inline std::vector<Cell> serials(std::initializer_list<int> s) {
  std::vector<Cell> p;
  for (int v : s) p.push_back(v - 1);
  return p;
}

}  // namespace acoga::test
