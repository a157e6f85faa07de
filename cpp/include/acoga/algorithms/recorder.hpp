// Keeps the best path so far and the history row of every iteration, for every planner alike.
#pragma once

#include <cmath>
#include <limits>

#include "acoga/path.hpp"
#include "acoga/result.hpp"

namespace acoga::algorithms {

class Recorder {
 public:
  explicit Recorder(RunResult& result) : r_(result) {}

  // Offers a candidate for the best path; lengths within 1e-9 of the best count as equal, so
  // the first iteration that reached a length keeps it.
  void offer(const Path& path, double length) {
    if (length < r_.length - 1e-9) {
      r_.length = length;
      r_.path = path;
      r_.found_iteration = static_cast<int>(r_.history.size()) + 1;  // the iteration being recorded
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
};

}  // namespace acoga::algorithms
