// acoga-bench: runs acoga's planners on Moving AI maps and writes one record per run.
// Errors in the input end the program with one line on stderr and exit status 2.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "acoga/acoga.hpp"
#include "host_info.hpp"
#include "json_writer.hpp"
#include "options.hpp"

namespace acoga::bench {
namespace {

struct Case {
  Cell start, goal;
  std::optional<double> listed_optimum;  // from the scenario file
  long line = 0;
  long long bucket = -1;
};

Cell parse_cell(const Grid& g, const std::string& s, const char* what) {
  const auto comma = s.find(',');
  if (comma == std::string::npos) return g.cell_of_serial(parse_whole(s, what), what);
  const long long x = parse_whole(s.substr(0, comma), std::string(what) + " x");
  const long long y = parse_whole(s.substr(comma + 1), std::string(what) + " y");
  if (x >= g.width() || y >= g.height())
    fail(std::string(what) + " (" + s + ") is off the " + std::to_string(g.width()) + " x " +
         std::to_string(g.height()) + " map");
  return g.index(int(x), int(y));
}

std::vector<Case> cases_of(const Options& o, const Grid& grid) {
  std::vector<Case> cases;
  if (o.scen.empty()) {
    cases.push_back({parse_cell(grid, o.start, "start"), parse_cell(grid, o.goal, "goal"), std::nullopt, 0, -1});
    return cases;
  }
  const auto scen = io::read_scenarios(o.scen);
  std::size_t first = 0, last = scen.size();
  if (!o.scenarios.empty()) {
    const auto colon = o.scenarios.find(':');
    if (colon == std::string::npos) fail("--scenarios takes A:B, got '" + o.scenarios + "'");
    if (colon > 0) first = std::size_t(parse_whole(o.scenarios.substr(0, colon), "--scenarios start"));
    if (colon + 1 < o.scenarios.size()) last = std::size_t(parse_whole(o.scenarios.substr(colon + 1), "--scenarios end"));
    if (first >= last || last > scen.size())
      fail("--scenarios " + o.scenarios + " is not a range inside the file's " + std::to_string(scen.size()) +
           " scenarios (0:" + std::to_string(scen.size()) + ")");
  }
  for (std::size_t i = first; i < last; ++i) {
    const auto& s = scen[i];
    if (o.bucket >= 0 && s.bucket != o.bucket) continue;
    Case c{s.start_cell(grid), s.goal_cell(grid), s.optimal_length, s.line, s.bucket};
    if (s.marked_unreachable()) c.listed_optimum = std::nullopt;
    cases.push_back(c);
  }
  if (cases.empty()) fail("no scenario of " + o.scen + " matches the selection");
  return cases;
}

struct Summary {
  int runs = 0, solved = 0, optimal = 0, invalid = 0;
  double gap_sum = 0;
  std::vector<double> seconds;
};

class Progress {
 public:
  Progress(bool on, long long total) : on_(on), total_(total) {}
  void advance(const std::string& label, long long by) {
    done_ += by;
    if (!on_) return;
    std::fprintf(stderr, "\r%-10s %lld/%lld runs", label.c_str(), done_, total_);
    std::fflush(stderr);
  }
  ~Progress() {
    if (on_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  long long total_, done_ = 0;
};

int run(const Options& o) {
  const Grid grid = io::read_map(o.map);
  const std::vector<Case> cases = cases_of(o, grid);
  const Params params = params_of(o);
  const std::string host = host_name(), cpu = cpu_model(), date = utc_now(), rule(to_string(o.rule));
  std::vector<std::uint64_t> seeds;
  for (long long r = 0; r < o.runs; ++r) seeds.push_back(o.seed + static_cast<std::uint64_t>(r));

  const bool csv = o.format == "csv";
  bool header_written = false;
  std::map<std::string, Summary> summary;
  Progress progress(o.progress == 1 || (o.progress < 0 && isatty(STDERR_FILENO)),
                    static_cast<long long>(cases.size() * o.algorithms.size()) * o.runs);
  int invalid = 0;
  for (const Case& c : cases) {
    grid.require_free(c.start, "start");
    grid.require_free(c.goal, "goal");
    const Problem problem(grid, c.start, c.goal, o.rule);
    for (const std::string& name : o.algorithms) {
      std::vector<PlanOutput> outs;
      if (name == "astar") {
        for (std::uint64_t s : seeds) {
          const auto t0 = std::chrono::steady_clock::now();
          const auto sp = shortest_path(grid, problem.moves(), c.start, c.goal);
          PlanOutput out;
          out.result.path = sp.path;
          out.result.length = out.result.optimal_length = sp.length;
          out.result.status = sp.reachable() ? Status::solved : Status::unreachable;
          out.result.seed = s;
          out.result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          outs.push_back(std::move(out));
        }
      } else {
        outs = plan_many(problem, parse_algorithm(name), params, seeds, static_cast<int>(o.threads));
      }
      progress.advance(name, static_cast<long long>(outs.size()));
      Summary& sum = summary[name];
      for (const PlanOutput& out : outs) {
        const RunResult& r = out.result;
        const bool valid = r.path.empty() || check_path(grid, problem.moves(), c.start, c.goal, r.path).valid;
        invalid += !valid;
        const double gap = r.path.empty() || !(r.optimal_length > 0) ? std::nan("") : (r.length - r.optimal_length) / r.optimal_length;
        double arrival = std::nan("");
        if (!r.history.arrived.empty() && r.ants > 0) {
          double total = 0;
          for (auto n : r.history.arrived) total += n;
          arrival = total / (double(r.ants) * double(r.history.arrived.size()));
        }
        Record rec;
        rec.add("tool", "acoga-bench").add("version", version).add("git_commit", git_commit())
            .add("host", host).add("cpu", cpu).add("date", date).add("map", o.map);
        if (c.line) rec.add("scenario_line", static_cast<long long>(c.line)).add("bucket", c.bucket);
        else rec.null("scenario_line").null("bucket");
        rec.add("start", Grid::serial_of(c.start)).add("goal", Grid::serial_of(c.goal))
            .add("start_x", grid.x_of(c.start)).add("start_y", grid.y_of(c.start))
            .add("goal_x", grid.x_of(c.goal)).add("goal_y", grid.y_of(c.goal))
            .add("diagonal", rule).add("algorithm", name).add("preset", o.preset)
            .add("seed", static_cast<unsigned long long>(r.seed));
        for (const auto& s : param_specs()) {
          const std::string key = "param_" + std::string(s.name);
          if (s.kind == ParamSpec::Kind::choice) rec.add(key, param_to_string(params, s));
          else rec.add(key, s.get(params));
        }
        rec.add("status", std::string(to_string(r.status))).add("length", r.length)
            .add("optimal_length", r.optimal_length).add("gap", gap)
            .add("listed_optimal_length", c.listed_optimum.value_or(std::nan("")))
            .add("found_iteration", r.found_iteration).add("iterations", static_cast<long long>(r.history.size()))
            .add("ga_generations", r.ga_generations).add("arrival_rate", arrival)
            .add("ant_steps", r.ant_steps).add("seconds", r.seconds)
            .add("valid", valid);
        if (o.history) rec.add_array("history_best", r.history.best).add_array("history_mean", r.history.mean)
                          .add_array("history_arrived", r.history.arrived);
        if (csv) {
          if (!header_written) rec.write_csv_header(std::cout);
          header_written = true;
          rec.write_csv(std::cout);
        } else {
          rec.write_json(std::cout);
        }
        ++sum.runs;
        sum.solved += r.status == Status::solved;
        sum.optimal += r.status == Status::solved && std::abs(r.length - r.optimal_length) < 1e-9;
        sum.invalid += !valid;
        if (std::isfinite(gap)) sum.gap_sum += gap;
        sum.seconds.push_back(r.seconds);
      }
    }
  }
  std::fprintf(stderr, "%-8s %7s %8s %8s %10s %12s\n", "planner", "runs", "solved", "optimal", "mean gap", "median ms");
  for (auto& [name, s] : summary) {
    std::sort(s.seconds.begin(), s.seconds.end());
    const double median = s.seconds.empty() ? 0 : s.seconds[s.seconds.size() / 2];
    std::fprintf(stderr, "%-8s %7d %7.1f%% %7.1f%% %9.3f%% %12.3f\n", name.c_str(), s.runs, 100.0 * s.solved / s.runs,
                 100.0 * s.optimal / s.runs, s.solved ? 100.0 * s.gap_sum / s.solved : std::nan(""), median * 1e3);
  }
  return invalid ? 1 : 0;
}

}  // namespace
}  // namespace acoga::bench

int main(int argc, char** argv) {
  try {
    return acoga::bench::run(acoga::bench::parse_options(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "acoga-bench: error: " << e.what() << '\n';
    return 2;
  }
}
