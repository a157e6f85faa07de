// The corridor phase (corridor = colony or hpa): before the grid colony runs, a route is chosen
// on the map's cluster abstraction (abstraction.hpp), by an ant colony on the abstract graph
// (ops/abstract_colony.hpp) or by A* on it (HPA*, abstract_astar.hpp: the exact-side
// yardstick), refined into a path on the grid inside the clusters it crosses, and improved as
// every iteration's best is (the pipeline's each and best: taut windows, relay). The colony
// chooses the corridor; the library's repair refines it.
//
// What the grid colony is handed (docs/planners.md, "Corridor"): the path as the best to beat,
// which bounds its walks as a relay leg's known path does (corridor_handoff = best), and with
// corridor_handoff = pheromone also the global update's deposit along it, as GA-ACA's GA hands
// its paths to its colony.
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

// Offers the corridor's path to `rec` before the first row and returns its moves (0 when the
// phase is off or found no route; it draws nothing when off).
template <class Field, class Pipeline>
std::size_t lead_with_corridor(const Problem& problem, const Params& p, Rng& rng, Field& tau, Recorder& rec,
                               Pipeline& pipeline) {
  if (p.corridor == Corridor::off) return 0;
  const AbstractQuery query(problem, abstraction(problem.grid(), problem.rule(), p.cluster));
  std::optional<AbstractRoute> route;
  if (p.corridor == Corridor::hpa) {
    route = abstract_astar(query);
  } else {
    ops::AbstractColony colony(ops::AbstractColonyConfig::of(p));
    if (auto found = colony(query, tau.levels(), rng)) {
      rec.count_steps(found->steps);
      route = std::move(found->route);
    }
  }
  if (!route) return 0;  // unreachable: the grid colony finds that out as it would without
  Path path = query.refine(*route, rng);
  pipeline.each(problem, path, rng);
  double length = path_length(problem.grid(), path);
  pipeline.best(problem, path, length, rng, rec);
  rec.offer_before_rows(path, length);
  if (p.corridor_handoff == CorridorHandoff::pheromone) tau.reinforce(problem.moves(), path, length, p.global_rate, p.Q);
  return path.size() - 1;
}

}  // namespace acoga::algorithms
