// What acoga-bench plans: the cases (start, goal and, from a scenario file, the listed optimum)
// that the options select. Every case is checked before anything runs, so that bad input ends
// the program before the first record is written.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "acoga/acoga.hpp"
#include "options.hpp"

namespace acoga::bench {

struct Case {
  Cell start = 0, goal = 0;
  std::optional<double> listed_optimum;  // from the scenario file; none when it marks "no path"
  long line = 0;                         // line in the scenario file (0: from --start/--goal)
  long long bucket = -1;
  long long index = -1;                  // 0-based index in the scenario file
};

// A serial, or x,y with y = 0 the bottom row.
inline Cell parse_cell(const Grid& g, const std::string& s, const char* what) {
  const auto comma = s.find(',');
  if (comma == std::string::npos) return g.cell_of_serial(parse_whole(s, what), what);
  const long long x = parse_whole(s.substr(0, comma), std::string(what) + " x");
  const long long y = parse_whole(s.substr(comma + 1), std::string(what) + " y");
  if (x >= g.width() || y >= g.height())
    fail(std::string(what) + " (" + s + ") is off the " + std::to_string(g.width()) + " x " +
         std::to_string(g.height()) + " map");
  return g.index(int(x), int(y));
}

// The indices of the scenarios the options select, in file order: --scenarios, then --bucket,
// then, in each bucket, the first --skip-per-bucket passed over and at most --per-bucket of the rest.
inline std::vector<std::size_t> select_scenarios(const std::vector<io::Scenario>& scen, const Options& o) {
  const auto n = static_cast<long long>(scen.size());
  Range range{0, n, 1};
  if (!o.scenarios.empty()) {
    range = parse_range(o.scenarios, n, "--scenarios");
    if (range.last > n)
      fail("--scenarios " + o.scenarios + " is not a range inside the file's " + std::to_string(n) +
           " scenarios (indices 0 to " + std::to_string(n - 1) + ")");
  }
  long long top = 0;
  for (const auto& s : scen) top = std::max(top, s.bucket + 1);
  const std::vector<Range> buckets = o.buckets.empty() ? std::vector<Range>{} : parse_list(o.buckets, top, "--bucket");
  std::map<long long, long long> taken;  // per bucket
  std::vector<std::size_t> out;
  for (long long i = range.first; i < range.last; i += range.step) {
    const auto& s = scen[static_cast<std::size_t>(i)];
    bool wanted = buckets.empty();
    for (const Range& b : buckets) wanted = wanted || b.contains(s.bucket);
    if (!wanted) continue;
    const long long k = taken[s.bucket]++ - o.skip_per_bucket;
    if (k < 0 || (o.per_bucket > 0 && k >= o.per_bucket)) continue;
    out.push_back(static_cast<std::size_t>(i));
  }
  if (out.empty()) fail("no scenario of " + o.scen + " matches the selection");
  return out;
}

inline std::vector<Case> cases_of(const Options& o, const Grid& grid) {
  std::vector<Case> cases;
  if (o.scen.empty()) {
    cases.push_back({parse_cell(grid, o.start, "start"), parse_cell(grid, o.goal, "goal"), std::nullopt, 0, -1, -1});
  } else {
    const auto scen = io::read_scenarios(o.scen);
    for (std::size_t i : select_scenarios(scen, o)) {
      const auto& s = scen[i];
      Case c{s.start_cell(grid), s.goal_cell(grid), s.optimal_length, s.line, s.bucket, static_cast<long long>(i)};
      if (s.marked_unreachable()) c.listed_optimum = std::nullopt;
      cases.push_back(c);
    }
  }
  for (const Case& c : cases) {
    const std::string where = c.line ? " (" + o.scen + " line " + std::to_string(c.line) + ")" : "";
    try {
      grid.require_free(c.start, "start");
      grid.require_free(c.goal, "goal");
    } catch (const InvalidArgument& e) {
      fail(e.what() + where);
    }
  }
  return cases;
}

}  // namespace acoga::bench
