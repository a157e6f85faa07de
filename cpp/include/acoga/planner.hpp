// One entry point for every planner of the registry (registry.hpp): plan(problem, algorithm,
// params, seed) returns a RunResult with a status; plan_many runs independent seeds on threads,
// in seed order.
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
  SnapshotOptions snapshots;    // the run's snapshots into result.snapshots (none by default)
  // plan_many calls it after each run (one call at a time, from any of its threads).
  std::function<void(const RunResult&)> on_run_done;
};

namespace detail {
// CPU time of the calling thread: unlike wall time, unaffected by other work on the machine.
inline double thread_cpu_seconds() noexcept {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) == 0) return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
#endif
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace detail

struct PlanOutput {
  RunResult result;
  ops::PheromoneArray pheromone;  // empty unless asked for (and for the GA)
};

// `optimum` is the A* result for the problem, when the caller has it already (plan_many).
inline PlanOutput plan_with(const Problem& problem, Algorithm algorithm, const Params& params, std::uint64_t seed,
                            const PlanOptions& options = {}, const ShortestPath* optimum = nullptr) {
  validate(params);
  require_snapshot_memory(problem.grid(), algorithm, params, options.snapshots);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = detail::thread_cpu_seconds();
  PlanOutput out;
  RunResult& r = out.result;
  r.seed = seed;
  r.rule = problem.rule();
  r.params = params;
  r.snapshots.options = options.snapshots;
  const ShortestPath own = optimum ? ShortestPath{} : shortest_path(problem.grid(), problem.moves(), problem.start(), problem.goal());
  const ShortestPath& best = optimum ? *optimum : own;
  r.optimal_length = best.length;
  if (!best.reachable()) {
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
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_seconds = detail::thread_cpu_seconds() - cpu0;
  return out;
}

inline RunResult plan(const Problem& problem, Algorithm algorithm, const Params& params, std::uint64_t seed) {
  return plan_with(problem, algorithm, params, seed).result;
}

// Independent runs, one per seed, on up to `threads` threads (0: the hardware's count); results
// in seed order, each a function of its seed alone.
inline std::vector<PlanOutput> plan_many(const Problem& problem, Algorithm algorithm, const Params& params,
                                         const std::vector<std::uint64_t>& seeds, int threads = 0,
                                         const PlanOptions& options = {}) {
  validate(params);
  const ShortestPath optimum = shortest_path(problem.grid(), problem.moves(), problem.start(), problem.goal());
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
        out[i] = plan_with(problem, algorithm, params, seeds[i], options, &optimum);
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

}  // namespace acoga
