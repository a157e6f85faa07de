// acoga-bench's command line.
#pragma once

#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "acoga/acoga.hpp"

namespace acoga::bench {

inline const char* usage = R"(usage: acoga-bench --map FILE (--start S --goal G | --scen FILE [--scenarios A:B] [--bucket N])
                   [--algorithm NAME[,NAME...]] [--runs N] [--seed BASE] [--threads T]
                   [--diagonal RULE] [--preset NAME] [--param NAME=VALUE]... [--format jsonl|csv]
                   [--history] [--progress | --no-progress] [--list-params]

Benchmark acoga's planners on a Moving AI map: one line per run on stdout (JSON Lines by
default), a summary table on stderr at the end.

Input
  --map FILE          Moving AI .map file
  --start S, --goal G start and goal cells: a serial (1 = bottom-left, the thesis's numbering)
                      or x,y with y = 0 the bottom row
  --scen FILE         Moving AI .scen file: plan its scenarios and compare with their optima
  --scenarios A:B     scenarios with index A <= i < B (0-based, file order; A: or :B allowed)
  --bucket N          only the scenarios of bucket N
Planners
  --algorithm LIST    comma-separated: ga, aca, ga-aca, aca-ga, astar (default aca-ga)
  --runs N            seeded runs per case and algorithm (default 10)
  --seed BASE         run r uses seed BASE + r (default 0)
  --threads T         worker threads (default: all cores); results do not depend on it
  --diagonal RULE     always | if_at_most_one_obstacle | only_when_no_obstacle | never
                      (default only_when_no_obstacle, the Moving AI rule)
  --preset NAME       default | thesis (the values the thesis prints)
  --param NAME=VALUE  set a planner parameter by name (repeatable); --list-params lists them
Output
  --format F          jsonl (default) or csv
  --history           add the per-iteration best-so-far and mean lengths to each record
  --progress          a progress line on stderr (default: only when stderr is a terminal)
  --list-params       print every parameter with its range, default and meaning, and exit
  -h, --help          this text

Exit status: 0 when every returned path passed the validity check, 1 when one did not, 2 for
bad input.
)";

struct Options {
  std::string map, scen, format = "jsonl", start, goal, scenarios, preset = "default";
  long long bucket = -1;
  std::vector<std::string> algorithms{"aca-ga"};
  std::vector<std::pair<std::string, std::string>> params;
  long long runs = 10, threads = 0;
  unsigned long long seed = 0;
  DiagonalRule rule = default_diagonal_rule;
  bool history = false;
  int progress = -1;  // -1: when stderr is a terminal
};

[[noreturn]] inline void fail(const std::string& msg) { throw InvalidArgument(msg); }

inline long long parse_whole(const std::string& s, const std::string& what) {
  const auto v = detail::parse_count(s);
  if (!v) fail(what + " '" + s + "' is not a non-negative whole number");
  return *v;
}

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t i = 0;
  for (std::size_t j; (j = s.find(sep, i)) != std::string::npos; i = j + 1) out.push_back(s.substr(i, j - i));
  out.push_back(s.substr(i));
  return out;
}

inline void list_params(std::ostream& out) {
  const Params defaults, thesis = preset("thesis");
  for (const auto& s : param_specs()) {
    out << s.name << "  (default " << param_to_string(defaults, s) << ", thesis " << param_to_string(thesis, s) << ")\n    "
        << s.doc << '\n';
  }
}

inline Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << usage;
      std::exit(0);
    }
    if (a == "--list-params") {
      list_params(std::cout);
      std::exit(0);
    }
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--map") o.map = value();
    else if (a == "--scen") o.scen = value();
    else if (a == "--scenarios") o.scenarios = value();
    else if (a == "--bucket") o.bucket = parse_whole(value(), "--bucket");
    else if (a == "--start") o.start = value();
    else if (a == "--goal") o.goal = value();
    else if (a == "--algorithm") o.algorithms = split(value(), ',');
    else if (a == "--runs") o.runs = parse_whole(value(), "--runs");
    else if (a == "--seed") o.seed = static_cast<unsigned long long>(parse_whole(value(), "--seed"));
    else if (a == "--threads") o.threads = parse_whole(value(), "--threads");
    else if (a == "--diagonal") o.rule = parse_diagonal_rule(value());
    else if (a == "--preset") o.preset = value();
    else if (a == "--format") o.format = value();
    else if (a == "--history") o.history = true;
    else if (a == "--progress") o.progress = 1;
    else if (a == "--no-progress") o.progress = 0;
    else if (a == "--param") {
      const std::string kv = value();
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) fail("--param takes NAME=VALUE, got '" + kv + "'");
      o.params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else fail("unknown option '" + a + "' (see --help)");
  }
  if (o.map.empty()) fail("--map is required (see --help)");
  if (o.scen.empty() == (o.start.empty() || o.goal.empty())) fail("give either --scen or both --start and --goal");
  if ((!o.scenarios.empty() || o.bucket >= 0) && o.scen.empty()) fail("--scenarios and --bucket need --scen");
  if (o.runs < 1 || o.runs > 1000000) fail("--runs must be between 1 and 1000000");
  if (o.threads > 1024) fail("--threads must be at most 1024");
  if (o.format != "jsonl" && o.format != "csv") fail("unknown format '" + o.format + "' (jsonl or csv)");
  for (const auto& name : o.algorithms) {  // unknown names fail here, before any work
    try {
      if (name != "astar") parse_algorithm(name);
    } catch (const InvalidArgument&) {
      fail("unknown algorithm '" + name + "' (expected one of: ga, aca, ga-aca, aca-ga, astar)");
    }
  }
  Params check = preset(o.preset);
  for (const auto& [k, v] : o.params) set_param_from_text(check, k, v);
  validate(check);
  return o;
}

inline Params params_of(const Options& o) {
  Params p = preset(o.preset);
  for (const auto& [k, v] : o.params) set_param_from_text(p, k, v);
  return p;
}

}  // namespace acoga::bench
