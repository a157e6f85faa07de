// One entry point for every planner of the registry (registry.hpp): plan(problem, algorithm,
// params, seed) returns a RunResult with a status; plan_many runs independent seeds on threads,
// in seed order. A run's seconds and cpu_seconds are the planner's alone, its setup included;
// the reference A* (optional) is timed apart.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <ctime>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "acoga/astar.hpp"
#include "acoga/connectivity.hpp"
#include "acoga/detail/cpu_clock.hpp"
#include "acoga/memory.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/registry.hpp"
#include "acoga/result.hpp"
#include "acoga/rng.hpp"

namespace acoga {

struct PlanOptions {
  PlanOptions() = default;
  explicit PlanOptions(bool keep) : keep_pheromone(keep) {}
  bool keep_pheromone = false;  // copy the final pheromone field into the result (cells x 8)
  // An A* for c* (optimal_length), timed apart (reference_seconds). Without it optimal_length is
  // NaN, and an unreachable goal is told by the grid's connectivity labels (connectivity.hpp).
  bool reference = true;
  SnapshotOptions snapshots;    // the run's snapshots into result.snapshots (none by default)
  bool keep_memory = false;     // what the planner learnt into result.memory (a session's keep)
  // plan_many calls it after each run (one call at a time, from any of its threads).
  std::function<void(const RunResult&)> on_run_done;
};

// The reference of a query: A*'s answer and the wall and CPU time it took.
struct Reference {
  ShortestPath optimum;
  double seconds = 0, cpu_seconds = 0;
};

inline Reference reference_of(const Problem& problem) {
  const detail::Stopwatch clock;
  Reference ref{shortest_path(problem.grid(), problem.moves(), problem.start(), problem.goal())};
  ref.seconds = clock.seconds();
  ref.cpu_seconds = clock.cpu_seconds();
  return ref;
}

struct PlanOutput {
  RunResult result;
  ops::PheromoneArray pheromone;  // empty unless asked for (and for the GA)
};

namespace detail {

// The run of plan_with, timed by `clock` (started before the problem was set up, so that the
// setup is the planner's time too). `ref` is the reference when the caller has it already
// (plan_many); the reference's own time is never the planner's.
inline PlanOutput run_timed(const Stopwatch& clock, const Problem& problem, Algorithm algorithm, const Params& params,
                            std::uint64_t seed, const PlanOptions& options, const Reference* ref) {
  validate(params);
  require_snapshot_memory(problem.grid(), algorithm, params, options.snapshots);
  PlanOutput out;
  RunResult& r = out.result;
  r.seed = seed;
  r.rule = problem.rule();
  r.params = params;
  r.snapshots.options = options.snapshots;
  r.memory.wanted = options.keep_memory;
  bool reachable = true;
  Reference own;  // the reference this call ran inside the clock's span, if any: taken out of it
  if (options.reference) {
    if (!ref) own = reference_of(problem);
    const Reference& use = ref ? *ref : own;
    r.optimal_length = use.optimum.length;
    r.reference_seconds = use.seconds;
    r.reference_cpu_seconds = use.cpu_seconds;
    reachable = use.optimum.reachable();
  } else {
    r.optimal_length = std::numeric_limits<double>::quiet_NaN();
    // A warm path (a session's, checked on this map) already says the goal is reachable: the
    // labels, which the session's change dropped, are not built again for it.
    const bool warm = problem.warm_paths() && !problem.warm_paths()->empty();
    reachable = warm || components(problem.grid(), problem.rule())->connected(problem.start(), problem.goal());
  }
  if (!reachable) {
    r.status = Status::unreachable;
  } else if (problem.start() == problem.goal()) {
    r.status = Status::solved;
    r.path = {problem.start()};
    r.length = 0;
  } else {
    Rng rng(seed);
    spec(algorithm).run(problem, params, rng, r, options.keep_pheromone ? &out.pheromone : nullptr);
    r.status = r.path.empty() ? Status::no_path : Status::solved;
    if (!r.path.empty()) {
      const PathCheck check = check_path(problem.grid(), problem.moves(), problem.start(), problem.goal(), r.path);
      if (!check) throw std::logic_error("acoga internal error: " + std::string(to_string(algorithm)) +
                                         " returned an invalid path: " + check.reason);
    }
  }
  r.seconds = clock.seconds() - own.seconds;
  r.cpu_seconds = clock.cpu_seconds() - own.cpu_seconds;
  // The rows hold the thread's CPU clock as they ended: made the planner's CPU so far.
  for (double& at : r.history.cpu_seconds) at -= clock.cpu0 + own.cpu_seconds;
  return out;
}

}  // namespace detail

// One run on a problem already set up (its move table built): the clock starts here.
inline PlanOutput plan_with(const Problem& problem, Algorithm algorithm, const Params& params, std::uint64_t seed,
                            const PlanOptions& options = {}, const Reference* reference = nullptr) {
  return detail::run_timed(detail::Stopwatch{}, problem, algorithm, params, seed, options, reference);
}

// One run of a query: the clock covers its setup (the problem, and the grid's move table or
// connectivity labels when this is the first query on the grid to need them).
inline PlanOutput plan_with(const Grid& grid, Cell start, Cell goal, DiagonalRule rule, Algorithm algorithm,
                            const Params& params, std::uint64_t seed, const PlanOptions& options = {}) {
  const detail::Stopwatch clock;
  const Problem problem(grid, start, goal, rule);
  return detail::run_timed(clock, problem, algorithm, params, seed, options, nullptr);
}

inline RunResult plan(const Problem& problem, Algorithm algorithm, const Params& params, std::uint64_t seed) {
  return plan_with(problem, algorithm, params, seed).result;
}

// Independent runs, one per seed, on up to `threads` threads (0: the hardware's count); results
// in seed order, each a function of its seed alone. The reference, when asked for, is one A*
// shared by the runs: each record gives its time as reference_seconds.
inline std::vector<PlanOutput> plan_many(const Problem& problem, Algorithm algorithm, const Params& params,
                                         const std::vector<std::uint64_t>& seeds, int threads = 0,
                                         const PlanOptions& options = {}) {
  validate(params);
  const Reference reference = options.reference ? reference_of(problem) : Reference{};
  std::vector<PlanOutput> out(seeds.size());
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(1, seeds.size())));
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  std::mutex report;
  auto worker = [&] {
    for (std::size_t i; !failed && (i = next.fetch_add(1)) < seeds.size();) {
      try {
        out[i] = plan_with(problem, algorithm, params, seeds[i], options, &reference);
        if (options.on_run_done) {
          const std::lock_guard<std::mutex> lock(report);
          options.on_run_done(out[i].result);
        }
      } catch (...) {
        if (!failed.exchange(true)) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

// Runs of a query set up here: the setup (the problem, and the grid's move table when this is
// the first query on the grid to need it) is billed to the first seed's run.
inline std::vector<PlanOutput> plan_many(const Grid& grid, Cell start, Cell goal, DiagonalRule rule,
                                         Algorithm algorithm, const Params& params,
                                         const std::vector<std::uint64_t>& seeds, int threads = 0,
                                         const PlanOptions& options = {}) {
  const detail::Stopwatch clock;
  const Problem problem(grid, start, goal, rule);
  const double setup_seconds = clock.seconds(), setup_cpu_seconds = clock.cpu_seconds();
  std::vector<PlanOutput> out = plan_many(problem, algorithm, params, seeds, threads, options);
  if (!out.empty()) out.front().result.seconds += setup_seconds, out.front().result.cpu_seconds += setup_cpu_seconds;
  return out;
}

}  // namespace acoga
