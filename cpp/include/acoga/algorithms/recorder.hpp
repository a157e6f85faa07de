// Keeps the best path so far and the history row of every iteration, for every planner alike,
// and the snapshots of the run when asked for them (result.hpp).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "acoga/detail/cpu_clock.hpp"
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

  // A phase (the GA's, the colony's) begins: its stall counts from here, or, after
  // carry_stall(), on from the run's last improvement, leaving the phase one iteration at least.
  void begin_phase() noexcept {
    phase_start_ = r_.history.size();
    stall_from_ = phase_start_;
    if (carry_ && stall_ > 0) {
      const std::size_t one_left = phase_start_ + 1 > std::size_t(stall_) ? phase_start_ + 1 - std::size_t(stall_) : 0;
      stall_from_ = std::max(last_improvement_, one_left);
    }
    carry_ = false;
    r_.stopped_by = StopReason::iterations;
  }
  // The next phase continues the search of this one (GA-ACA's colony after its GA): the rows
  // of this one without a shorter path count towards the next one's stall.
  void carry_stall() noexcept { carry_ = true; }

  // Whether the phase should stop before its next iteration, and if so why (kept in the result).
  // Checked between iterations only, so a run bounded by iterations alone never reads the clock.
  bool budget_spent() {
    if (stall_ > 0 && r_.history.size() - std::max(last_improvement_, stall_from_) >= std::size_t(stall_)) {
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

  // A path found before the first row (the corridor phase, algorithms/corridor.hpp): its
  // found_iteration is 0, and the stall counts from the first row.
  void offer_before_rows(const Path& path, double length) {
    if (r_.history.size() == 0 && length < r_.length - 1e-9) {
      r_.length = length;
      r_.path = path;
      r_.found_iteration = 0;
    }
  }

  void end_iteration(double iteration_best, double mean, int arrived, Phase phase) {
    History& h = r_.history;
    h.best.push_back(r_.length);
    h.iteration_best.push_back(iteration_best);
    h.mean.push_back(mean);
    h.arrived.push_back(arrived);
    h.phase.push_back(static_cast<std::uint8_t>(phase));
    h.cpu_seconds.push_back(acoga::detail::thread_cpu_seconds());  // plan_with makes it the run's CPU so far
  }

  void count_steps(long long steps) noexcept { r_.ant_steps += steps; }
  // A grid colony's construction (the run's own, not a relay leg's or the corridor's).
  void count_walks(long long walks, long long steps, long long cut) noexcept {
    r_.walks += walks;
    r_.walk_steps += steps;
    r_.walks_cut += cut;
  }

  // Whether the row just ended is one of every N to snapshot. The caller takes it with
  // snapshot_colony or snapshot_population, which read the run's state and change none of it.
  bool snapshot_due() const noexcept {
    const int every = r_.snapshots.options.every;
    return every > 0 && !r_.snapshots.truncated && r_.history.size() % static_cast<std::size_t>(every) == 0;
  }
  // Whether the phase just ended has rows and its last one no snapshot yet: called after a
  // phase's loop, whatever stopped it (iterations, stall, time), so the last row is always shown.
  bool snapshot_pending() const noexcept {
    const Snapshots& s = r_.snapshots;
    return s.options.every > 0 && !s.truncated && r_.history.size() > phase_start_ &&
           (s.frames.empty() || s.frames.back().iteration != static_cast<int>(r_.history.size()));
  }

  // The field as one float per cell, its largest outgoing pheromone (what plots.plot_pheromone
  // draws of the final field). get() reads a block not yet filled as tau0 without filling it.
  template <class Field>
  void snapshot_colony(const Field& tau, const Path* iteration_best) {
    Snapshot s = frame(iteration_best);
    s.pheromone.resize(static_cast<std::size_t>(tau.cells()));
    const double top = tau.levels().tau_max;
    for (Cell c = 0; c < tau.cells(); ++c) {
      double most = 0;
      for (int d = 0; d < 8; ++d) most = std::max(most, tau.get(c, d));
      s.pheromone[static_cast<std::size_t>(c)] = static_cast<float>(std::min(most, top));
    }
    keep(std::move(s));
  }

  void snapshot_population(const std::vector<Path>& population, const Path* iteration_best) {
    Snapshot s = frame(iteration_best);
    s.population = population;
    keep(std::move(s));
  }

  // Bytes one snapshot holds: 4 a cell of field, 4 a cell of every path.
  static double snapshot_bytes(const Snapshot& s) noexcept {
    double cells = double(s.pheromone.size() + s.iteration_best.size() + s.best.size());
    for (const Path& p : s.population) cells += double(p.size());
    return 4 * cells + double(sizeof(Snapshot));
  }

  double best_length() const noexcept { return r_.length; }
  const Path& best_path() const noexcept { return r_.path; }
  // The time the run has left under its time_limit, in seconds (at most 0 once spent); infinite
  // when it has none.
  double seconds_left() const {
    if (!timed_) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(deadline_ - std::chrono::steady_clock::now()).count();
  }

 private:
  Snapshot frame(const Path* iteration_best) const {
    Snapshot s;
    s.iteration = static_cast<int>(r_.history.size());
    s.phase = static_cast<Phase>(r_.history.phase.back());
    if (iteration_best) s.iteration_best = *iteration_best;
    s.best = r_.path;
    return s;
  }
  void keep(Snapshot&& s) {
    Snapshots& all = r_.snapshots;
    const double bytes = snapshot_bytes(s);
    if (all.bytes + bytes > all.options.max_bytes) {
      all.truncated = true;
      return;
    }
    all.bytes += bytes;
    all.frames.push_back(std::move(s));
  }

  RunResult& r_;
  int stall_;
  bool timed_;
  std::chrono::steady_clock::time_point deadline_;
  std::size_t phase_start_ = 0, stall_from_ = 0, last_improvement_ = 0;  // history rows
  bool carry_ = false;
};

}  // namespace acoga::algorithms
