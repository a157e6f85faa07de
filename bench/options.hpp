// acoga-bench's command line: parse_options() turns the arguments into what to do (run, print
// the help, list the parameters), or throws InvalidArgument with a one-line reason. It never
// prints or exits, so that tests can call it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "acoga/acoga.hpp"

namespace acoga::bench {

inline const char* usage_head = R"(usage: acoga-bench --map FILE (--start S --goal G | --scen FILE [--scenarios RANGE] [--bucket LIST]
                   [--per-bucket K] [--skip-per-bucket J]) [--algorithm LIST] [--runs N] [--seed BASE] [--threads T]
                   [--diagonal RULE] [--preset NAME] [--param NAME=VALUE]... [--no-reference] [--format jsonl|csv]
                   [--output FILE] [--history] [--path] [--progress | --no-progress] [--list-params]

Benchmark acoga's planners on a Moving AI map: one line per run on stdout (JSON Lines by
default), a summary table on stderr at the end.

Input
  --map FILE          Moving AI .map file
  --start S, --goal G start and goal cells: a serial (1 = bottom-left, the thesis's numbering)
                      or x,y with y = 0 the bottom row
  --scen FILE         Moving AI .scen file: plan its scenarios and compare with their optima
  --scenarios RANGE   scenarios by index (0-based, file order): A:B is A <= i < B, A:B:S every
                      S-th of them; A: and :B allowed
  --bucket LIST       only these buckets: numbers and ranges (A:B, A:B:S) separated by commas
  --per-bucket K      at most the first K selected scenarios of each bucket
  --skip-per-bucket J pass over the first J selected scenarios of each bucket (before
                      --per-bucket): scenarios held out from those a protocol tuned on
Planners
  --algorithm LIST    comma-separated planners (below), astar, or all (every planner);
                      default aca-ga
  --runs N            seeded runs per case and algorithm (default 10)
  --seed BASE         run r uses seed BASE + r (default 0)
  --threads T         worker threads (default 0: all cores); results do not depend on it
  --diagonal RULE     always | if_at_most_one_obstacle | only_when_no_obstacle | never
                      (default only_when_no_obstacle, the Moving AI rule)
  --preset NAME       a preset of parameters (below; default: default)
  --param NAME=VALUE  set a planner parameter by name (repeatable); --list-params lists them
  --no-reference      no reference A* a case: optimal_length and gap are NaN, and an unreachable
                      goal is told by the map's connectivity labels (default: a reference, timed
                      apart as reference_seconds; seconds and cpu_seconds are the planner's alone)
Output
  --format F          jsonl (default) or csv
  --output FILE       write the records to FILE instead of stdout
  --history           add the history (per iteration: best-so-far, best and mean lengths,
                      arrivals, phase) to each record, as one object
  --path              add the returned path (serials, start to goal) to each record
  --progress          a progress line on stderr (default: only when stderr is a terminal)
  --list-params       print every parameter with its range, default and meaning, and exit
  -h, --help          this text

Exit status: 0 when every returned path passed the validity check, 1 when one did not, 2 for
bad input.

The planners (--algorithm NAME)
)";

// Column-aligned "  NAME  TEXT" lines.
inline std::string listed(std::string_view name, std::string_view text) {
  std::string n(name);
  n.resize(std::max<std::size_t>(n.size() + 2, 10), ' ');
  return "  " + n + std::string(text) + "\n";
}

// The help: the fixed text, then a line for each planner of the registry.
inline std::string usage() {
  std::string out = usage_head;
  for (const AlgorithmSpec& s : registry()) out += listed(s.name, s.summary);
  out += "\nThe presets (--preset NAME): what each sets, and what it is for\n";
  for (const PresetInfo& s : preset_table) out += listed(s.name, std::string(s.adds) + "; for " + std::string(s.purpose));
  return out;
}

enum class Action { run, help, list_params };

struct Options {
  Action action = Action::run;
  std::string map, scen, format = "jsonl", output, start, goal, scenarios, buckets, preset = "default";
  long long per_bucket = 0;  // 0: all
  long long skip_per_bucket = 0;
  std::vector<std::string> algorithms{"aca-ga"};
  std::vector<std::pair<std::string, std::string>> params;
  long long runs = 10, threads = 0;
  unsigned long long seed = 0;
  DiagonalRule rule = default_diagonal_rule;
  bool history = false;
  bool path = false;
  bool reference = true;  // a reference A* a case (--no-reference: none)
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

// A:B or A:B:S (A and B may be left out: 0 and `end`), as first, last (exclusive), step.
struct Range {
  long long first = 0, last = 0, step = 1;
  bool contains(long long i) const noexcept { return i >= first && i < last && (i - first) % step == 0; }
};

inline Range parse_range(const std::string& text, long long end, const std::string& what) {
  const auto parts = split(text, ':');
  if (parts.size() < 2 || parts.size() > 3) fail(what + " takes A:B or A:B:S, got '" + text + "'");
  Range r{0, end, 1};
  if (!parts[0].empty()) r.first = parse_whole(parts[0], what + " start");
  if (!parts[1].empty()) r.last = parse_whole(parts[1], what + " end");
  if (parts.size() == 3) r.step = parse_whole(parts[2], what + " step");
  if (r.step < 1) fail(what + " step must be at least 1, got '" + text + "'");
  if (r.first >= r.last) fail(what + " " + text + " is empty (A must be below B)");
  return r;
}

// Numbers and ranges separated by commas: "3", "0:10", "0:100:10", "2,5:8".
inline std::vector<Range> parse_list(const std::string& text, long long end, const std::string& what) {
  std::vector<Range> out;
  for (const std::string& item : split(text, ',')) {
    if (item.find(':') != std::string::npos) {
      out.push_back(parse_range(item, end, what));
    } else {
      const long long n = parse_whole(item, what);
      out.push_back({n, n + 1, 1});
    }
  }
  return out;
}

// Syntax only: the ends of open ranges are known once the scenario file is read.
inline constexpr long long open_end = 1LL << 60;

inline const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const AlgorithmSpec& s : registry()) v.emplace_back(s.name);
    return v;
  }();
  return names;
}

inline void list_params(std::ostream& out) {
  std::vector<Params> presets;
  for (auto name : preset_names) presets.push_back(preset(name));
  for (const auto& s : param_specs()) {
    out << s.name << "  (";
    for (std::size_t i = 0; i < presets.size(); ++i)
      out << (i ? ", " : "") << preset_names[i] << ' ' << param_to_string(presets[i], s);
    out << ")\n    " << s.doc << '\n';
  }
}

inline Params params_of(const Options& o) {
  Params p = preset(o.preset);
  for (const auto& [k, v] : o.params) set_param_from_text(p, k, v);
  validate(p);
  return p;
}

// The arguments as given (argv[0] is skipped). Checks everything that needs no file.
inline Options parse_options(const std::vector<std::string>& args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      o.action = Action::help;
      return o;
    }
    if (a == "--list-params") {
      o.action = Action::list_params;
      return o;
    }
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) fail("option " + a + " needs a value");
      return args[++i];
    };
    if (a == "--map") o.map = value();
    else if (a == "--scen") o.scen = value();
    else if (a == "--scenarios") o.scenarios = value();
    else if (a == "--bucket") o.buckets = value();
    else if (a == "--per-bucket") o.per_bucket = parse_whole(value(), "--per-bucket");
    else if (a == "--skip-per-bucket") o.skip_per_bucket = parse_whole(value(), "--skip-per-bucket");
    else if (a == "--start") o.start = value();
    else if (a == "--goal") o.goal = value();
    else if (a == "--algorithm") o.algorithms = split(value(), ',');
    else if (a == "--runs") o.runs = parse_whole(value(), "--runs");
    else if (a == "--seed") o.seed = static_cast<unsigned long long>(parse_whole(value(), "--seed"));
    else if (a == "--threads") o.threads = parse_whole(value(), "--threads");
    else if (a == "--diagonal") o.rule = parse_diagonal_rule(value());
    else if (a == "--preset") o.preset = value();
    else if (a == "--format") o.format = value();
    else if (a == "--output") o.output = value();
    else if (a == "--history") o.history = true;
    else if (a == "--path") o.path = true;
    else if (a == "--no-reference") o.reference = false;
    else if (a == "--progress") o.progress = 1;
    else if (a == "--no-progress") o.progress = 0;
    else if (a == "--param") {
      const std::string& kv = value();
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) fail("--param takes NAME=VALUE, got '" + kv + "'");
      o.params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else fail("unknown option '" + a + "' (see --help)");
  }
  if (o.map.empty()) fail("--map is required (see --help)");
  if (!o.scen.empty() && (!o.start.empty() || !o.goal.empty())) fail("give either --scen or --start and --goal, not both");
  if (o.scen.empty() && (o.start.empty() || o.goal.empty())) fail("give either --scen or both --start and --goal");
  if ((!o.scenarios.empty() || !o.buckets.empty() || o.per_bucket || o.skip_per_bucket) && o.scen.empty())
    fail("--scenarios, --bucket, --per-bucket and --skip-per-bucket need --scen");
  if (o.runs < 1 || o.runs > 1000000) fail("--runs must be between 1 and 1000000");
  if (o.threads > 1024) fail("--threads must be at most 1024");
  if (o.format != "jsonl" && o.format != "csv") fail("unknown format '" + o.format + "' (jsonl or csv)");
  std::vector<std::string> names;  // "all" stands for every planner
  for (const auto& name : o.algorithms) {
    if (name == "all") names.insert(names.end(), planner_names().begin(), planner_names().end());
    else names.push_back(name);
  }
  o.algorithms = names;
  for (const auto& name : o.algorithms) {  // unknown names fail here, before any work
    if (name == "astar") continue;
    try {
      parse_algorithm(name);
    } catch (const InvalidArgument&) {
      fail("unknown algorithm '" + name + "' (expected one of: " + algorithm_names() + ", astar, or all)");
    }
  }
  if (!o.scenarios.empty()) parse_range(o.scenarios, open_end, "--scenarios");
  if (!o.buckets.empty()) parse_list(o.buckets, open_end, "--bucket");
  params_of(o);  // every parameter name and value, checked now
  return o;
}

inline Options parse_options(int argc, char** argv) {
  return parse_options(std::vector<std::string>(argv + (argc > 0 ? 1 : 0), argv + argc));
}

}  // namespace acoga::bench
