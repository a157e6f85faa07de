// The improvement pipeline every planner runs on the paths it finds (beyond the thesis), in one
// order, written once here:
//
//   each(path)  on every candidate (an ant's path, a GA individual, an SA neighbour):
//               shortcut, then string pulling when taut = all;
//   (the planner's own step: ACA-GA's crossover, say)
//   best(path)  on the iteration's best: string pulling when taut = best; then, when it is
//               shorter than any path before, relay (ops/relay.hpp), each leg planned by a colony
//               of its own, and tightening once more.
//
// A Pipeline belongs to one phase of one run: its operators keep scratch space and the
// tightening's last fixed point, so it is never shared between threads.
#pragma once

#include <optional>
#include <utility>

#include "acoga/algorithms/colony_search.hpp"
#include "acoga/algorithms/recorder.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/relay.hpp"
#include "acoga/ops/shortcut.hpp"
#include "acoga/ops/tighten.hpp"
#include "acoga/params.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/result.hpp"
#include "acoga/rng.hpp"

namespace acoga::algorithms {

// The parameters the pipeline reads.
struct PipelineConfig {
  bool shortcut = true;
  TautOn taut = TautOn::best;
  ops::TightenConfig tighten{};
  ops::Relay relay{};  // span 0: off

  static PipelineConfig of(const Params& p) {
    return {p.shortcut == Switch::on, p.taut, ops::TightenConfig::of(p), ops::Relay{p.relay, p.relay_passes}};
  }
};

// `LegSearch`: the colony search that plans a relay leg (a ColonySearch; ACA-GA's legs are
// planned by ACA-GA's colony, the others' by plain ACA's).
template <class LegSearch = ColonySearch<>>
class Pipeline {
 public:
  // `relay = false` turns the relay off whatever the parameters say (GA-ACA's GA phase seeds
  // the colony; it does not relay).
  explicit Pipeline(const Params& p, bool relay = true, LegSearch legs = {})
      : p_(&p), config_(PipelineConfig::of(p)), tighten_(config_.tighten), legs_(std::move(legs)) {
    if (!relay) config_.relay.span = 0;
  }

  // Whether each() can change a path at all (the colony then skips writing the paths out).
  bool improves_each() const noexcept { return config_.shortcut || config_.taut == TautOn::all; }

  // True when the path changed.
  bool each(const Problem& problem, Path& path, Rng& rng) {
    const bool cut = config_.shortcut && shortcut_(problem, path);
    return (config_.taut == TautOn::all && tighten_(problem, path, rng)) || cut;
  }

  // A path repaired as an iteration's best is (each, then best); its length after.
  double repair(const Problem& problem, Path& path, Rng& rng, Recorder& rec) {
    each(problem, path, rng);
    double length = path_length(problem.grid(), path);
    best(problem, path, length, rng, rec);
    return length;
  }

  // Shortcut alone (the GA's first population).
  bool cut(const Problem& problem, Path& path) { return config_.shortcut && shortcut_(problem, path); }

  // The iteration's best, `length` kept its length; changed(was, now) is told each time it
  // changes. True when the path changed.
  template <class Changed>
  bool best(const Problem& problem, Path& path, double& length, Rng& rng, Recorder& rec, Changed&& changed) {
    const auto remeasure = [&] {
      const double now = path_length(problem.grid(), path);
      changed(length, now);
      length = now;
    };
    const bool pulled = config_.taut == TautOn::best && tighten_(problem, path, rng);
    if (pulled) remeasure();
    const bool relayed = config_.relay.span > 0 && length < rec.best_length() && relay(problem, path, rng, rec);
    if (relayed) {
      tighten_(problem, path, rng);
      remeasure();
    }
    return pulled || relayed;
  }
  bool best(const Problem& problem, Path& path, double& length, Rng& rng, Recorder& rec) {
    return best(problem, path, length, rng, rec, [](double, double) {});
  }

 private:
  // Each leg planned by a colony of its own, with the run's parameters but for its ants and
  // stall limit, on a field of its own, within what is left of the run's time limit. Its ant
  // steps are the run's.
  bool relay(const Problem& problem, Path& path, Rng& rng, Recorder& rec) {
    const Params& p = *p_;
    Params leg_params = p;
    leg_params.relay = 0;
    leg_params.ants = p.relay_ants;
    leg_params.stall = p.relay_stall;
    return config_.relay(problem, path, [&](const Problem& leg, std::size_t moves) -> std::optional<Path> {
      if (p.time_limit > 0) {
        leg_params.time_limit = rec.seconds_left();
        if (leg_params.time_limit <= 0) return std::nullopt;
      }
      RunResult sub;
      Recorder leg_rec(sub, leg_params);
      ops::CompactPheromoneField tau(leg.grid().size(), ops::resolve_levels(leg, ops::LevelsConfig::of(leg_params)));
      Pipeline leg_pipeline(leg_params, false, legs_);
      legs_.iterate(leg, leg_params, rng, tau, leg_rec, leg_pipeline, moves);
      rec.count_steps(sub.ant_steps);
      if (sub.path.empty()) return std::nullopt;
      return std::move(sub.path);
    });
  }

  const Params* p_;  // the run's, for the legs' colonies
  PipelineConfig config_;
  ops::Shortcut shortcut_;
  ops::Tighten tighten_;
  LegSearch legs_;
};

}  // namespace acoga::algorithms
