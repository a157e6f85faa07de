// What one planner run returns: the best path with its length beside the exact optimum, and a
// per-iteration history kept as one vector per column, cheap to hand to numpy.
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "acoga/diagonal_rule.hpp"
#include "acoga/params.hpp"
#include "acoga/path.hpp"
#include "acoga/planner_memory.hpp"

namespace acoga {

enum class Status : std::uint8_t {
  solved,       // a path was found
  unreachable,  // the goal cannot be reached from the start (A* or the connectivity labels prove it); nothing ran
  no_path,      // the goal is reachable but the run found no path (every ant died, say)
};

inline constexpr std::string_view to_string(Status s) noexcept {
  switch (s) {
    case Status::solved: return "solved";
    case Status::unreachable: return "unreachable";
    case Status::no_path: return "no_path";
  }
  return "?";
}

// Which phase of a hybrid an iteration belongs to.
enum class Phase : std::uint8_t { ga = 0, aca = 1 };

// What ended a run's last phase: its iterations ran out, its time budget, or a stall.
enum class StopReason : std::uint8_t { iterations, time_limit, stall };

inline constexpr std::string_view to_string(StopReason s) noexcept {
  switch (s) {
    case StopReason::iterations: return "iterations";
    case StopReason::time_limit: return "time_limit";
    case StopReason::stall: return "stall";
  }
  return "?";
}

struct History {
  std::vector<double> best;            // best-so-far length (inf before anything arrived)
  std::vector<double> iteration_best;  // best length of this iteration (inf when none arrived)
  std::vector<double> mean;            // mean length of this iteration's paths (NaN when none)
  std::vector<std::int32_t> arrived;   // ants that reached the goal (GA: valid individuals)
  std::vector<std::uint8_t> phase;     // Phase of each iteration
  std::vector<double> cpu_seconds;     // the planner's CPU time by the row's end (a measured time)

  std::size_t size() const noexcept { return best.size(); }
  // Equal runs: every column but the measured cpu_seconds.
  bool operator==(const History& o) const {
    auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
      if (a.size() != b.size()) return false;
      for (std::size_t i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i] || (a[i] != a[i] && b[i] != b[i]))) return false;  // NaN equals NaN here
      return true;
    };
    return same(best, o.best) && same(iteration_best, o.iteration_best) && same(mean, o.mean) &&
           arrived == o.arrived && phase == o.phase;
  }
};

// What the run looked like at one history row, for pictures of the colony at work (acoga
// animate). Taken after the row's updates, so the field is the one the next iteration reads.
struct Snapshot {
  int iteration = 0;                 // 1-based history row
  Phase phase = Phase::aca;
  Path iteration_best;               // the row's best path; empty when nothing arrived
  Path best;                         // the best path so far; empty before anything arrived
  std::vector<float> pheromone;      // colony rows: per cell, its largest outgoing pheromone; GA rows: empty
  std::vector<Path> population;      // GA rows: the population; colony rows: empty
};

// Snapshots are a recording option, not a parameter: they change nothing the run computes (no
// random draws, no filled pheromone blocks), so a run's record and hashes stay as they were.
struct SnapshotOptions {
  int every = 0;  // a snapshot every this many history rows and at each phase's last; 0: none
  // The snapshots' bytes may not exceed this: a run whose estimate does is refused before it
  // starts (memory.hpp), and a run whose paths come out longer than estimated keeps the
  // snapshots taken so far (`truncated`).
  double max_bytes = 256e6;
};

struct Snapshots {
  SnapshotOptions options;
  std::vector<Snapshot> frames;
  double bytes = 0;        // what the frames hold
  bool truncated = false;  // stopped at max_bytes before the run ended
};

// The fields a record of the run holds, and their order, are visit_record's (record.hpp).
struct RunResult {
  Status status = Status::no_path;
  Path path;                                                 // best path found; empty if none
  double length = std::numeric_limits<double>::infinity();   // its length
  double optimal_length = std::numeric_limits<double>::infinity();  // c*, by A* (NaN without a reference)
  int found_iteration = 0;  // 1-based history index where `length` was first reached; 0 if none
  int ga_generations = 0;   // GA phase length inside the history (GA-ACA; GA: all of it)
  int ants = 0;             // ants (or individuals) per iteration, for arrival rates
  long long ant_steps = 0;  // steps the ants took over the run (moves, backtracks, drops); 0 for the GA
  long long walks = 0;       // the run's grid colony's construction walks (relay legs and the corridor apart)
  long long walk_steps = 0;  // their steps, as ant_steps counts them
  long long walks_cut = 0;   // of them, those the walk_limit stopped
  double seconds = 0;       // wall time of the run, its setup included, the reference not
  double cpu_seconds = 0;   // CPU time of the thread that ran it, likewise (NaN where not available)
  double reference_seconds = 0;      // wall time of the reference A* (0 without one)
  double reference_cpu_seconds = 0;  // its CPU time, likewise
  StopReason stopped_by = StopReason::iterations;
  std::uint64_t seed = 0;
  DiagonalRule rule = default_diagonal_rule;
  Params params;
  History history;
  Snapshots snapshots;  // none unless PlanOptions::snapshots asks (not part of the record)
  PlannerMemory memory;  // none unless PlanOptions::keep_memory asks (not part of the record)
};

}  // namespace acoga
