// acoga-bench: runs acoga's planners on grid maps and writes one JSON line per run.
// Errors in the input end the program with one line on stderr and exit status 2.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "acoga/acoga.hpp"

namespace {

const char* usage = R"(usage: acoga-bench --map FILE [--scen FILE [--scenarios A:B] | --start S --goal G]
                   [--algorithm astar] [--diagonal RULE] [--format jsonl|csv]

Plan on a Moving AI .map and write one line per run to stdout (JSON Lines, or CSV).

  --map FILE        Moving AI .map file
  --scen FILE       Moving AI .scen file: plan its scenarios and compare with their optima
  --scenarios A:B   the scenarios with index A <= i < B (0-based, file order; default all)
  --start S         start cell: a serial (1 = bottom-left) or x,y (y = 0 the bottom row)
  --goal G          goal cell, as --start
  --algorithm NAME  planner (default astar)
  --diagonal RULE   always | if_at_most_one_obstacle | only_when_no_obstacle | never
                    (default only_when_no_obstacle, the Moving AI rule)
  --format F        jsonl (default) or csv
  -h, --help        this text
)";

struct Options {
  std::string map, scen, algorithm = "astar", format = "jsonl", start, goal, scenarios;
  acoga::DiagonalRule rule = acoga::default_diagonal_rule;
};

[[noreturn]] void fail(const std::string& msg) {
  throw acoga::InvalidArgument(msg);
}

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << usage;
      std::exit(0);
    }
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--map") o.map = value();
    else if (a == "--scen") o.scen = value();
    else if (a == "--scenarios") o.scenarios = value();
    else if (a == "--start") o.start = value();
    else if (a == "--goal") o.goal = value();
    else if (a == "--algorithm") o.algorithm = value();
    else if (a == "--diagonal") o.rule = acoga::parse_diagonal_rule(value());
    else if (a == "--format") o.format = value();
    else fail("unknown option '" + a + "' (see --help)");
  }
  if (o.map.empty()) fail("--map is required (see --help)");
  if (o.scen.empty() == (o.start.empty() || o.goal.empty()))
    fail("give either --scen or both --start and --goal");
  if (o.algorithm != "astar") fail("unknown algorithm '" + o.algorithm + "' (available: astar)");
  if (o.format != "jsonl" && o.format != "csv") fail("unknown format '" + o.format + "' (jsonl or csv)");
  return o;
}

long long parse_int(const std::string& s, const std::string& what) {
  const auto v = acoga::detail::parse_count(s);
  if (!v) fail(what + " '" + s + "' is not a non-negative whole number");
  return *v;
}

acoga::Cell parse_cell(const acoga::Grid& g, const std::string& s, const char* what) {
  const auto comma = s.find(',');
  if (comma == std::string::npos) return g.cell_of_serial(parse_int(s, what), what);
  const long long x = parse_int(s.substr(0, comma), std::string(what) + " x");
  const long long y = parse_int(s.substr(comma + 1), std::string(what) + " y");
  if (x >= g.width() || y >= g.height())
    fail(std::string(what) + " (" + s + ") is off the " + std::to_string(g.width()) + " x " +
         std::to_string(g.height()) + " map");
  return g.index(int(x), int(y));
}

struct Case {
  acoga::Cell start, goal;
  std::optional<double> optimum;  // from the scenario file
  long line = 0;
};

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", ch);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

int run(const Options& o) {
  const acoga::Grid grid = acoga::io::read_map(o.map);
  std::vector<Case> cases;
  if (!o.scen.empty()) {
    const auto scen = acoga::io::read_scenarios(o.scen);
    std::size_t first = 0, last = scen.size();
    if (!o.scenarios.empty()) {
      const auto colon = o.scenarios.find(':');
      if (colon == std::string::npos) fail("--scenarios takes A:B, got '" + o.scenarios + "'");
      first = std::size_t(parse_int(o.scenarios.substr(0, colon), "--scenarios start"));
      if (colon + 1 < o.scenarios.size()) last = std::size_t(parse_int(o.scenarios.substr(colon + 1), "--scenarios end"));
      if (first >= last || last > scen.size())
        fail("--scenarios " + o.scenarios + " is not a range inside the file's " + std::to_string(scen.size()) + " scenarios");
    }
    for (std::size_t i = first; i < last; ++i) {
      const auto& s = scen[i];
      Case c{s.start_cell(grid), s.goal_cell(grid), s.optimal_length, s.line};
      if (s.marked_unreachable()) c.optimum = std::nullopt;
      cases.push_back(c);
    }
  } else {
    cases.push_back({parse_cell(grid, o.start, "start"), parse_cell(grid, o.goal, "goal"), std::nullopt, 0});
  }

  const acoga::MoveTable moves(grid, o.rule);
  const bool csv = o.format == "csv";
  if (csv) std::cout << "tool,version,map,scenario_line,algorithm,diagonal,start,goal,length,optimal_length,gap,valid,seconds\n";
  int invalid = 0;
  for (const Case& c : cases) {
    grid.require_free(c.start, "start");
    grid.require_free(c.goal, "goal");
    const auto t0 = std::chrono::steady_clock::now();
    const auto sp = acoga::shortest_path(grid, moves, c.start, c.goal);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool valid = !sp.reachable() || acoga::check_path(grid, moves, c.start, c.goal, sp.path).valid;
    invalid += !valid;
    const double opt = c.optimum.value_or(std::nan(""));
    const double gap = c.optimum && *c.optimum > 0 ? (sp.length - opt) / opt : std::nan("");
    const std::string rule(acoga::to_string(o.rule));
    if (csv) {
      std::cout << "acoga-bench," << acoga::version << ',' << o.map << ',' << c.line << ',' << o.algorithm << ','
                << rule << ',' << acoga::Grid::serial_of(c.start) << ',' << acoga::Grid::serial_of(c.goal) << ','
                << (sp.reachable() ? number(sp.length) : "") << ',' << (c.optimum ? number(opt) : "") << ','
                << (std::isfinite(gap) ? number(gap) : "") << ',' << (valid ? "true" : "false") << ','
                << number(seconds) << '\n';
    } else {
      std::cout << "{\"tool\":\"acoga-bench\",\"version\":" << json_string(acoga::version)
                << ",\"map\":" << json_string(o.map) << ",\"scenario_line\":" << c.line
                << ",\"algorithm\":" << json_string(o.algorithm) << ",\"diagonal\":" << json_string(rule)
                << ",\"start\":" << acoga::Grid::serial_of(c.start) << ",\"goal\":" << acoga::Grid::serial_of(c.goal)
                << ",\"length\":" << number(sp.length) << ",\"optimal_length\":" << number(opt)
                << ",\"gap\":" << number(gap) << ",\"valid\":" << (valid ? "true" : "false")
                << ",\"seconds\":" << number(seconds) << "}\n";
    }
  }
  return invalid ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse_args(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "acoga-bench: error: " << e.what() << '\n';
    return 2;
  }
}
