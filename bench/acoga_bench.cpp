// acoga-bench: runs acoga's planners on Moving AI maps and writes one record per run.
// Errors in the input end the program with one line on stderr and exit status 2.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "acoga/acoga.hpp"
#include "cases.hpp"
#include "host_info.hpp"
#include "json_writer.hpp"
#include "options.hpp"

namespace acoga::bench {
namespace {

// The process's peak resident memory. Linux's VmHWM starts afresh at exec; getrusage's maximum
// does not (it keeps the parent's, when a large process such as Python started this one).
double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

// Refuses a run that could not fit in memory (acoga/memory.hpp), rather than have the system kill it.
void check_memory(const Grid& grid, const Params& p, long long runs_in_flight) {
  try {
    require_memory(grid, p, runs_in_flight);
  } catch (const InvalidArgument& e) {
    fail(e.what());
  }
}

struct Summary {
  int runs = 0, solved = 0, optimal = 0, invalid = 0, with_arrival = 0, with_gap = 0;
  double gap_sum = 0, arrival_sum = 0, cpu_sum = 0;
  long long steps = 0;
  std::vector<double> seconds;
};

class Progress {
 public:
  Progress(bool on, long long total) : on_(on), total_(total), t0_(std::chrono::steady_clock::now()) {}
  void set_stage(std::string stage) { stage_ = std::move(stage); }
  void advance() {
    ++done_;
    if (!on_) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    if (done_ < total_ && t - shown_ < 0.2) return;
    shown_ = t;
    std::fprintf(stderr, "\r%-32s %lld/%lld runs, %.1f s ", stage_.c_str(), done_, total_, t);
    std::fflush(stderr);
  }
  ~Progress() {
    if (on_ && done_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  long long total_, done_ = 0;
  std::chrono::steady_clock::time_point t0_;
  double shown_ = -1;
  std::string stage_;
};

// The record's parameters are the invocation's, for A* as for the planners.
RunResult astar_run(const Problem& problem, const Params& params, std::uint64_t seed) {
  const Reference ref = reference_of(problem);  // the A* every planner's reference is, timed alike
  RunResult r;
  r.path = ref.optimum.path;
  r.length = r.optimal_length = ref.optimum.length;
  r.status = ref.optimum.reachable() ? Status::solved : Status::unreachable;
  r.seed = seed;
  r.rule = problem.rule();
  r.params = params;
  r.seconds = ref.seconds;
  r.cpu_seconds = ref.cpu_seconds;
  return r;
}

int run(const Options& o) {
  const Grid grid = io::read_map(o.map);
  const std::vector<Case> cases = cases_of(o, grid);
  const Params params = params_of(o);
  const long long threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  check_memory(grid, params, std::min(threads, o.runs));

  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output, std::ios::binary | std::ios::trunc);
    if (!file) fail("cannot write " + o.output);
  }
  std::ostream& out = o.output.empty() ? std::cout : file;

  const std::string host = host_name(), cpu = cpu_model(), date = utc_now();
  std::vector<std::uint64_t> seeds;
  for (long long r = 0; r < o.runs; ++r) seeds.push_back(o.seed + static_cast<std::uint64_t>(r));

  const bool csv = o.format == "csv";
  bool header_written = false;
  std::map<std::string, Summary> summary;
  Progress progress(o.progress == 1 || (o.progress < 0 && isatty(STDERR_FILENO)),
                    static_cast<long long>(cases.size() * o.algorithms.size()) * o.runs);
  int invalid = 0;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const Case& c = cases[ci];
    const Problem problem(grid, c.start, c.goal, o.rule);
    for (const std::string& name : o.algorithms) {
      progress.set_stage("case " + std::to_string(ci + 1) + "/" + std::to_string(cases.size()) + " " + name);
      std::vector<RunResult> results;
      if (name == "astar") {
        for (std::uint64_t s : seeds) {
          results.push_back(astar_run(problem, params, s));
          progress.advance();
        }
      } else {
        PlanOptions options;
        options.reference = o.reference;
        options.on_run_done = [&](const RunResult&) { progress.advance(); };
        for (auto& po : plan_many(grid, c.start, c.goal, o.rule, parse_algorithm(name), params, seeds,
                                  static_cast<int>(o.threads), options))
          results.push_back(std::move(po.result));
      }
      Summary& sum = summary[name];
      for (const RunResult& r : results) {
        const bool valid = r.path.empty() || check_path(grid, problem.moves(), c.start, c.goal, r.path).valid;
        invalid += !valid;
        const double gap = relative_gap(r.length, r.optimal_length);
        const double arrival = arrival_rate(r);
        Record rec;
        rec.add("tool", "acoga-bench").add("version", version).add("git_commit", git_commit())
            .add("host", host).add("cpu", cpu).add("date", date).add("map", o.map).add("scen", o.scen)
            .add("case", static_cast<long long>(ci));
        if (c.line) rec.add("scenario_index", c.index).add("scenario_line", static_cast<long long>(c.line)).add("bucket", c.bucket);
        else rec.null("scenario_index").null("scenario_line").null("bucket");
        rec.add("start", Grid::serial_of(c.start)).add("goal", Grid::serial_of(c.goal))
            .add("start_x", grid.x_of(c.start)).add("start_y", grid.y_of(c.start))
            .add("goal_x", grid.x_of(c.goal)).add("goal_y", grid.y_of(c.goal))
            .add("algorithm", name).add("preset", o.preset);
        visit_record(r, [&](std::string_view key, const auto& value) { rec.add(std::string(key), value); });
        rec.add("gap", gap).add("listed_optimal_length", c.listed_optimum.value_or(std::nan("")))
            .add("arrival_rate", arrival).add("valid", valid).add("peak_rss_mb", peak_rss_mb());
        if (o.history) {
          Record columns;
          visit_history(r.history, [&](std::string_view key, const auto& column) { columns.add_array(std::string(key), column); });
          rec.add_record("history", columns);
        }
        if (o.path) {
          std::vector<long long> serials;
          for (Cell c : r.path) serials.push_back(Grid::serial_of(c));
          rec.add_array("path", serials);
        }
        if (csv) {
          if (!header_written) rec.write_csv_header(out);
          header_written = true;
          rec.write_csv(out);
        } else {
          rec.write_json(out);
        }
        ++sum.runs;
        sum.solved += r.status == Status::solved;
        sum.optimal += r.status == Status::solved && std::abs(r.length - r.optimal_length) < 1e-9;
        sum.invalid += !valid;
        if (std::isfinite(gap)) sum.gap_sum += gap, ++sum.with_gap;
        if (std::isfinite(arrival)) sum.arrival_sum += arrival, ++sum.with_arrival;
        sum.cpu_sum += r.cpu_seconds;
        sum.steps += r.ant_steps;
        sum.seconds.push_back(r.seconds);
      }
      out.flush();
      if (!out) fail("writing the records failed" + (o.output.empty() ? std::string() : " (" + o.output + ")"));
    }
  }
  std::fprintf(stderr, "%-8s %6s %7s %8s %9s %8s %10s %12s\n", "planner", "runs", "solved", "optimal", "mean gap",
               "arrived", "median ms", "steps/cpu-s");
  for (auto& [name, s] : summary) {
    std::sort(s.seconds.begin(), s.seconds.end());
    const double median = s.seconds.empty() ? 0 : s.seconds[s.seconds.size() / 2];
    const double rate = s.cpu_sum > 0 && s.steps ? double(s.steps) / s.cpu_sum : std::nan("");
    std::fprintf(stderr, "%-8s %6d %6.1f%% %7.1f%% %8.3f%% %7.1f%% %10.3f %12.3g\n", name.c_str(), s.runs,
                 100.0 * s.solved / s.runs, 100.0 * s.optimal / s.runs, s.with_gap ? 100.0 * s.gap_sum / s.with_gap : std::nan(""),
                 s.with_arrival ? 100.0 * s.arrival_sum / s.with_arrival : std::nan(""), median * 1e3, rate);
  }
  std::fprintf(stderr, "peak resident memory %.1f MB\n", peak_rss_mb());
  return invalid ? 1 : 0;
}

}  // namespace
}  // namespace acoga::bench

int main(int argc, char** argv) {
  using namespace acoga::bench;
  try {
    const Options o = parse_options(argc, argv);
    switch (o.action) {
      case Action::help: std::cout << usage(); return 0;
      case Action::list_params: list_params(std::cout); return 0;
      case Action::run: break;
    }
    return run(o);
  } catch (const std::bad_alloc&) {
    std::cerr << "acoga-bench: error: out of memory (fewer ants, a smaller population or fewer --threads may fit)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "acoga-bench: error: " << e.what() << '\n';
    return 2;
  }
}
