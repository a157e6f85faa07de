// The colony's search loop (thesis 3.2.2): per iteration the ants' construction, the
// improvement pipeline on what they found (algorithms/pipeline.hpp) with the planner's own step
// between its stages, the pheromone update, and one history row. ACA, ACA-GA, GA-ACA's colony
// phase and the relay's leg colonies all run it.
#pragma once

#include <cmath>
#include <variant>

#include "acoga/algorithms/recorder.hpp"
#include "acoga/ops/colony.hpp"
#include "acoga/ops/heuristic.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/pheromone_update.hpp"
#include "acoga/ops/transition.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::algorithms {

// The planner's own step of plain ACA: leaves the iteration's best as it is.
struct NoImprovement {
  bool operator()(const Problem&, ops::Colony&, const ops::Construction&, Path&, double&, Rng&) const {
    return false;
  }
};

template <class Improve = NoImprovement>
struct ColonySearch {
  Improve improve{};

  // Runs p.iterations iterations on `tau`, recording each as a history row of the colony phase;
  // `pipeline` improves the ants' paths (its relay plans legs with a search like this one).
  // `known_moves`: the moves of a path known before the run (a relay leg's), which bounds the
  // walks from the first iteration on, as the best path's moves do later. `fence`: cells the
  // ants never enter (the corridor's band).
  template <class Field, class Pipeline>
  void iterate(const Problem& problem, const Params& p, Rng& rng, Field& tau, Recorder& rec, Pipeline& pipeline,
               std::size_t known_moves = 0, const ops::VisitedSet* fence = nullptr) const {
    const ops::TransitionRule rule{p.alpha, p.q0};
    ops::Heuristic eta_beta = ops::make_heuristic(problem, p.C, p.beta);
    ops::Colony colony(problem, p.ants, p.max_steps);
    colony.fence(fence);
    const auto limit_walks = [&](std::size_t moves) {
      if (p.walk_limit > 0 && moves > 0) colony.limit_walks(static_cast<long long>(std::ceil(p.walk_limit * double(moves))));
    };
    limit_walks(known_moves);
    ops::PheromoneUpdate update = ops::make_pheromone_update(ops::UpdateConfig::of(p));
    Path best;
    bool arrived = false;  // in the last iteration, for its snapshot
    rec.begin_phase();
    std::visit(
        [&](auto& u) {
          for (int it = 0; it < p.iterations && !rec.budget_spent(); ++it) {
            ops::Construction c = colony.construct(
                rule, tau, eta_beta, p.dead_end, rng, [&](const ops::StepMoves& step) { u.after_step(tau, step); });
            rec.count_steps(c.steps);
            rec.count_walks(c.walks, c.steps, c.cut);
            if (pipeline.improves_each())
              c = colony.refine(c, [&](Path& path) { return pipeline.each(problem, path, rng); });
            double best_length = c.best_length;
            if (c.best >= 0) {
              best = colony.ant(c.best).path;
              improve(problem, colony, c, best, best_length, rng);
              pipeline.best(problem, best, best_length, rng, rec);
              rec.offer(best, best_length);
            }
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
};

}  // namespace acoga::algorithms
