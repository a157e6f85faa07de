// The ant colony algorithm (thesis 3.2.2), assembled from the transition rule, the colony's
// construction, a pheromone update model and an optional improvement step that runs after each
// iteration's construction (ACA-GA's crossover, algorithms/aca_ga.hpp; nothing for plain ACA).
#pragma once

#include <cmath>
#include <optional>
#include <variant>

#include "acoga/algorithms/recorder.hpp"
#include "acoga/ops/colony.hpp"
#include "acoga/ops/heuristic.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/pheromone_update.hpp"
#include "acoga/ops/relay.hpp"
#include "acoga/ops/shortcut.hpp"
#include "acoga/ops/tighten.hpp"
#include "acoga/ops/transition.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::algorithms {

// The improvement step of plain ACA: leaves the iteration's best as it is.
struct NoImprovement {
  bool operator()(const Problem&, const ops::Colony&, const ops::Construction&, Path&, double&, Rng&) const {
    return false;
  }
};

// ACA itself is AntColony<>.
template <class Improve = NoImprovement>
struct AntColony {
  Improve improve{};
  ops::Shortcut shortcut{};

  // Runs p.iterations iterations on `tau`, recording each as a history row of the ACA phase.
  // `known_moves`: the moves of a path known before the run (a relay leg's), which bounds the
  // walks from the first iteration on, as the best path's moves do later.
  template <class Field>
  void iterate(const Problem& problem, const Params& p, Rng& rng, Field& tau, Recorder& rec,
               std::size_t known_moves = 0) const {
    const ops::TransitionRule rule{p.alpha, p.q0};
    const ops::Heuristic eta_beta = ops::make_heuristic(problem, p.C, p.beta);
    ops::Colony colony(problem, p.ants, p.max_steps);
    const auto limit_walks = [&](std::size_t moves) {
      if (p.walk_limit > 0 && moves > 0) colony.limit_walks(static_cast<long long>(std::ceil(p.walk_limit * double(moves))));
    };
    limit_walks(known_moves);
    const ops::PheromoneUpdate update = ops::make_pheromone_update(p);
    const ops::Tighten tighten(p);
    Path best;
    bool arrived = false;  // in the last iteration, for its snapshot
    rec.begin_phase();
    std::visit(
        [&](const auto& u) {
          for (int it = 0; it < p.iterations && !rec.budget_spent(); ++it) {
            ops::Construction c = colony.construct(
                rule, tau, eta_beta, p.dead_end, rng, [&](const ops::StepMoves& step) { u.after_step(tau, step); });
            rec.count_steps(c.steps);
            if (p.shortcut == Switch::on || p.taut == TautOn::all)
              c = colony.refine(c, [&](Path& path) {
                const bool cut = p.shortcut == Switch::on && shortcut(problem, path);
                return (p.taut == TautOn::all && tighten(problem, path, rng)) || cut;
              });
            double best_length = c.best_length;
            if (c.best >= 0) best = colony.ant(c.best).path;
            improve(problem, colony, c, best, best_length, rng);
            if (p.taut == TautOn::best && c.best >= 0 && tighten(problem, best, rng)) best_length = path_length(problem.grid(), best);
            if (p.relay > 0 && c.best >= 0 && best_length < rec.best_length() && relay_legs(problem, p, best, rng, rec)) {
              tighten(problem, best, rng);
              best_length = path_length(problem.grid(), best);
            }
            if (c.best >= 0) rec.offer(best, best_length);
            // A walk longer than walk_limit times the best path's moves cannot end shorter than it
            // by much, and on a large map such walks are searches of whole regions.
            if (!rec.best_path().empty()) limit_walks(rec.best_path().size() - 1);
            const bool any = !rec.best_path().empty();
            const ops::IterationPaths paths{colony,          c,
                                            c.best >= 0 ? &best : nullptr,
                                            best_length,     any ? &rec.best_path() : nullptr,
                                            rec.best_length()};
            u.after_iteration(tau, problem.moves(), paths);
            rec.end_iteration(best_length, c.mean_length, static_cast<int>(c.arrived.size()), Phase::aca);
            arrived = c.best >= 0;
            if (rec.snapshot_due()) rec.snapshot_colony(tau, arrived ? &best : nullptr);
          }
          if (rec.snapshot_pending()) rec.snapshot_colony(tau, arrived ? &best : nullptr);
        },
        update);
  }

  // Relay (ops/relay.hpp): each leg planned by a colony of its own, with the run's parameters
  // but for its ants and stall limit, on a field of its own, within what is left of the run's
  // time limit. Its ant steps are the run's.
  bool relay_legs(const Problem& problem, const Params& p, Path& best, Rng& rng, Recorder& rec) const {
    Params leg_params = p;
    leg_params.relay = 0;
    leg_params.ants = p.relay_ants;
    leg_params.stall = p.relay_stall;
    const ops::Relay relay{p.relay, p.relay_passes};
    return relay(problem, best, [&](const Problem& leg, std::size_t moves) -> std::optional<Path> {
      if (p.time_limit > 0) {
        leg_params.time_limit = rec.seconds_left();
        if (leg_params.time_limit <= 0) return std::nullopt;
      }
      RunResult sub;
      Recorder leg_rec(sub, leg_params);
      ops::CompactPheromoneField tau(leg.grid().size(), ops::resolve_levels(leg, leg_params));
      iterate(leg, leg_params, rng, tau, leg_rec, moves);
      rec.count_steps(sub.ant_steps);
      if (sub.path.empty()) return std::nullopt;
      return std::move(sub.path);
    });
  }

  void run(const Problem& problem, const Params& p, Rng& rng, RunResult& result,
           ops::PheromoneArray* final_pheromone) const {
    ops::CompactPheromoneField tau(problem.grid().size(), ops::resolve_levels(problem, p));
    Recorder rec(result, p);
    iterate(problem, p, rng, tau, rec);
    result.ants = p.ants;
    if (final_pheromone) *final_pheromone = tau.values();
  }
};

}  // namespace acoga::algorithms
