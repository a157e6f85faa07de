// Keeps the best path so far and the history row of every iteration, for every planner alike.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "acoga/params.hpp"
#include "acoga/path.hpp"
#include "acoga/result.hpp"

namespace acoga::algorithms {

class Recorder {
 public:
  // The budget (time_limit, stall) comes from the run's parameters; the clock starts here.
  Recorder(RunResult& result, const Params& p)
      : r_(result), stall_(p.stall), timed_(p.time_limit > 0),
        deadline_(std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(timed_ ? p.time_limit : 0))) {}

  // A phase (the GA's, the colony's) begins: its stall counts from here.
  void begin_phase() noexcept {
    phase_start_ = r_.history.size();
    r_.stopped_by = StopReason::iterations;
  }

  // Whether the phase should stop before its next iteration, and if so why (kept in the result).
  // Checked between iterations only, so a run bounded by iterations alone never reads the clock.
  bool budget_spent() {
    if (stall_ > 0 && r_.history.size() - std::max(last_improvement_, phase_start_) >= std::size_t(stall_)) {
      r_.stopped_by = StopReason::stall;
      return true;
    }
    if (timed_ && std::chrono::steady_clock::now() >= deadline_) {
      r_.stopped_by = StopReason::time_limit;
      return true;
    }
    return false;
  }

  // Offers a candidate for the best path; lengths within 1e-9 of the best count as equal, so
  // the first iteration that reached a length keeps it.
  void offer(const Path& path, double length) {
    if (length < r_.length - 1e-9) {
      r_.length = length;
      r_.path = path;
      r_.found_iteration = static_cast<int>(r_.history.size()) + 1;  // the iteration being recorded
      last_improvement_ = r_.history.size() + 1;
    }
  }

  void end_iteration(double iteration_best, double mean, int arrived, Phase phase) {
    History& h = r_.history;
    h.best.push_back(r_.length);
    h.iteration_best.push_back(iteration_best);
    h.mean.push_back(mean);
    h.arrived.push_back(arrived);
    h.phase.push_back(static_cast<std::uint8_t>(phase));
  }

  void count_steps(long long steps) noexcept { r_.ant_steps += steps; }

  double best_length() const noexcept { return r_.length; }
  const Path& best_path() const noexcept { return r_.path; }

 private:
  RunResult& r_;
  int stall_;
  bool timed_;
  std::chrono::steady_clock::time_point deadline_;
  std::size_t phase_start_ = 0, last_improvement_ = 0;  // history rows
};

}  // namespace acoga::algorithms
