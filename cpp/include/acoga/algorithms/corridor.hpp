// The corridor phase (corridor = colony or hpa): before a planner's search runs, a route is chosen
// on the map's cluster abstraction (abstraction.hpp), by an ant colony on the abstract graph
// (ops/abstract_colony.hpp) or by A* on it (HPA*, abstract_astar.hpp: the exact-side
// yardstick), refined into a path on the grid inside the clusters it crosses, and improved as
// every iteration's best is (the pipeline's each and best: taut windows, relay). The colony
// chooses the corridor; the library's repair refines it.
//
// What each planner is handed (docs/planners.md, "Corridor"): a colony (ACA, ACA-GA) gets the
// path as the best to beat, which bounds its walks as a relay leg's known path does
// (corridor_handoff = best), and with corridor_handoff = pheromone also the global update's
// deposit along it, as GA-ACA's GA hands its paths to its colony; the GA (and GA-ACA's GA phase)
// gets it as one individual of its first population, whose crossover exchanges its stretches
// with the others' at shared cells; SA starts from it.
#pragma once

#include <cstddef>
#include <optional>

#include "acoga/abstract_astar.hpp"
#include "acoga/abstract_query.hpp"
#include "acoga/abstraction.hpp"
#include "acoga/algorithms/recorder.hpp"
#include "acoga/ops/abstract_colony.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::algorithms {

// The corridor's path, refined on the grid and not yet improved; nothing when the phase is off
// (it then draws nothing) or found no route. Its ant steps are counted in `rec`; the abstract
// colony stops early when the run's time_limit is spent.
inline std::optional<Path> corridor_path(const Problem& problem, const Params& p, const ops::PheromoneLevels& levels,
                                         Rng& rng, Recorder& rec) {
  if (p.corridor == Corridor::off) return std::nullopt;
  const AbstractQuery query(problem, abstraction(problem.grid(), problem.rule(), p.cluster));
  std::optional<AbstractRoute> route;
  if (p.corridor == Corridor::hpa) {
    route = abstract_astar(query);
  } else {
    ops::AbstractColony colony(ops::AbstractColonyConfig::of(p));
    if (auto found = colony(query, levels, rng, [&] { return rec.seconds_left() <= 0; })) {
      rec.count_steps(found->steps);
      route = std::move(found->route);
    }
  }
  if (!route) return std::nullopt;  // unreachable: the planner finds that out as it would without
  return query.refine(*route, rng);
}

// The same for a planner without a field of its own (GA, GA-ACA's GA phase, SA): the abstract
// colony's levels are those a field would have.
inline std::optional<Path> corridor_path(const Problem& problem, const Params& p, Rng& rng, Recorder& rec) {
  if (p.corridor == Corridor::off) return std::nullopt;
  return corridor_path(problem, p, ops::resolve_levels(problem, ops::LevelsConfig::of(p)), rng, rec);
}

// A colony's corridor phase: offers the corridor's path, improved as a best path, to `rec`
// before the first row and returns its moves (0 when the phase is off or found no route).
template <class Field, class Pipeline>
std::size_t lead_with_corridor(const Problem& problem, const Params& p, Rng& rng, Field& tau, Recorder& rec,
                               Pipeline& pipeline) {
  std::optional<Path> found = corridor_path(problem, p, tau.levels(), rng, rec);
  if (!found) return 0;
  Path& path = *found;
  pipeline.each(problem, path, rng);
  double length = path_length(problem.grid(), path);
  pipeline.best(problem, path, length, rng, rec);
  rec.offer_before_rows(path, length);
  if (p.corridor_handoff == CorridorHandoff::pheromone) tau.reinforce(problem.moves(), path, length, p.global_rate, p.Q);
  return path.size() - 1;
}

}  // namespace acoga::algorithms
