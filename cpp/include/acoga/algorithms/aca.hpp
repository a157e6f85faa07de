// The ant colony algorithm (thesis 3.2.2): the colony's search loop (colony_search.hpp) on a
// field of its own, with the improvement pipeline (pipeline.hpp) and an optional step of its
// own after each iteration's construction (ACA-GA's crossover, aca_ga.hpp; nothing for ACA),
// after the corridor phase when one is asked for (corridor.hpp).
#pragma once

#include "acoga/algorithms/colony_search.hpp"
#include "acoga/algorithms/corridor.hpp"
#include "acoga/algorithms/pipeline.hpp"
#include "acoga/algorithms/recorder.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/result.hpp"
#include "acoga/rng.hpp"

namespace acoga::algorithms {

// ACA itself is AntColony<>.
template <class Improve = NoImprovement>
struct AntColony {
  Improve improve{};

  void run(const Problem& problem, const Params& p, Rng& rng, RunResult& result,
           ops::PheromoneArray* final_pheromone) const {
    ops::CompactPheromoneField tau(problem.grid().size(), ops::resolve_levels(problem, ops::LevelsConfig::of(p)));
    if (problem.warm_field()) tau.load(*problem.warm_field());  // a session's kept field
    Recorder rec(result, p);
    const ColonySearch<Improve> search{improve};
    Pipeline<ColonySearch<Improve>> pipeline(p, true, search);
    const CorridorLead lead = lead_with_corridor(problem, p, rng, tau, rec, pipeline);
    search.iterate(problem, p, rng, tau, rec, pipeline, lead.moves, lead.fence ? &*lead.fence : nullptr);
    result.ants = p.ants;
    if (final_pheromone) *final_pheromone = tau.values();
    if (result.memory.wanted) result.memory.field = tau.touched();
  }
};

}  // namespace acoga::algorithms
