// The corridor phase (corridor = colony or hpa): before a planner's search runs, a route is chosen
// on the map's cluster abstraction (abstraction.hpp), by an ant colony on the abstract graph
// (ops/abstract_colony.hpp) or by A* on it (HPA*, abstract_astar.hpp: the exact-side
// yardstick), refined into a path on the grid inside the clusters it crosses, and improved as
// every iteration's best is (the pipeline's each and best: taut windows, relay). The colony
// chooses the corridor; the library's repair refines it. With corridor_score = grid the colony
// scores its routes by their repaired length (scored_on_the_grid), so that it learns from what a
// route gives once repaired, not from its length on the abstract graph; with corridor_band a
// colony's grid ants walk only near the corridor's paths (corridor_fence).
//
// What each planner is handed (docs/planners.md, "Corridor"): a colony (ACA, ACA-GA) gets the
// path as the best to beat, which bounds its walks as a relay leg's known path does
// (corridor_handoff = best), and with corridor_handoff = pheromone also the global update's
// deposit along it, as GA-ACA's GA hands its paths to its colony; the GA (and GA-ACA's GA phase)
// gets it as one individual of its first population, whose crossover exchanges its stretches
// with the others' at shared cells; SA starts from it.
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "acoga/abstract_astar.hpp"
#include "acoga/abstract_query.hpp"
#include "acoga/abstraction.hpp"
#include "acoga/algorithms/pipeline.hpp"
#include "acoga/algorithms/recorder.hpp"
#include "acoga/ops/abstract_colony.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/visited.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::algorithms {

// corridor_score = grid: the abstract colony with each iteration's best route refined on the grid
// and repaired as a best path is (the default pipeline: shortcut, taut window, relay when shorter
// than every path before it, its legs planned by ACA), that length its score. Each distinct route
// is repaired once (the colony converges, and its later iterations' bests cost nothing) and
// offered to `rec`; the paths come back repaired, the shortest first, up to corridor_routes of
// them.
inline std::vector<Path> scored_on_the_grid(const Problem& problem, const Params& p, const AbstractQuery& query,
                                            const ops::PheromoneLevels& levels, Rng& rng, Recorder& rec) {
  Pipeline<> pipeline(p);
  std::map<AbstractRoute, double> seen;
  std::vector<std::pair<double, Path>> repaired;
  const auto score = [&](const AbstractRoute& route, double) {
    const auto known = seen.find(route);
    if (known != seen.end()) return known->second;
    Path path = query.refine(route, rng);
    const double length = pipeline.repair(problem, path, rng, rec);
    rec.offer_before_rows(path, length);
    seen.emplace(route, length);
    repaired.emplace_back(length, std::move(path));
    return length;
  };
  ops::AbstractColony colony(ops::AbstractColonyConfig::of(p));
  if (auto found = colony(query, levels, rng, [&] { return rec.seconds_left() <= 0; }, score))
    rec.count_steps(found->steps);
  std::stable_sort(repaired.begin(), repaired.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Path> paths;
  for (auto& r : repaired) {
    if (paths.size() == static_cast<std::size_t>(std::max(p.corridor_routes, 1))) break;
    paths.push_back(std::move(r.second));
  }
  return paths;
}

// The corridor's paths, refined on the grid and not yet improved (with corridor_score = grid:
// improved, scored_on_the_grid's): one a corridor the abstract colony kept (corridor_routes;
// HPA*'s one route), its best route's first; none when the phase is off (it then draws nothing)
// or found no route. Their ant steps are counted in `rec`; the
// abstract colony stops early when the run's time_limit is spent.
// A session's warm start (Problem::warm_paths) takes the corridor's place: its paths are handed
// over as the corridor's would be, and the corridor's phase does not run.
inline std::vector<Path> corridor_paths(const Problem& problem, const Params& p, const ops::PheromoneLevels& levels,
                                        Rng& rng, Recorder& rec) {
  if (problem.warm_paths() && !problem.warm_paths()->empty()) return *problem.warm_paths();
  if (p.corridor == Corridor::off) return {};
  const AbstractQuery query(problem, abstraction(problem.grid(), problem.rule(), p.cluster));
  std::vector<AbstractRoute> routes;
  if (p.corridor == Corridor::hpa) {
    if (auto route = abstract_astar(query)) routes.push_back(std::move(*route));
  } else if (p.corridor_score == CorridorScore::grid) {
    return scored_on_the_grid(problem, p, query, levels, rng, rec);
  } else {
    ops::AbstractColony colony(ops::AbstractColonyConfig::of(p));
    if (auto found = colony(query, levels, rng, [&] { return rec.seconds_left() <= 0; })) {
      rec.count_steps(found->steps);
      routes = std::move(found->routes);
    }
  }
  // None when unreachable: the planner finds that out as it would without.
  std::vector<Path> paths;
  for (const AbstractRoute& route : routes) paths.push_back(query.refine(route, rng));
  return paths;
}

// The same for a planner without a field of its own (GA, GA-ACA's GA phase, SA): the abstract
// colony's levels are those a field would have.
inline std::vector<Path> corridor_paths(const Problem& problem, const Params& p, Rng& rng, Recorder& rec) {
  if (problem.warm_paths() && !problem.warm_paths()->empty()) return *problem.warm_paths();
  if (p.corridor == Corridor::off) return {};
  return corridor_paths(problem, p, ops::resolve_levels(problem, ops::LevelsConfig::of(p)), rng, rec);
}

// Of the corridor's paths, each improved (`improve(path)` returns its length then) and offered
// to `rec` before the first row, in turn (so that relay works only on a path that could be the
// run's best), the index of the shortest; the paths keep their improvements.
template <class Improve>
std::size_t shortest_improved(std::vector<Path>& paths, Recorder& rec, Improve&& improve) {
  std::size_t best = 0;
  double best_length = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const double length = improve(paths[i]);
    rec.offer_before_rows(paths[i], length);
    if (length < best_length - 1e-9) best = i, best_length = length;
  }
  return best;
}

// The fence of corridor_band (b > 0): every cell but those of the clusters within b - 1
// clusters (across, down or diagonally) of one that `paths` cross. The paths' own cells are
// outside it, so the goal stays reachable within.
inline ops::VisitedSet corridor_fence(const Problem& problem, const Abstraction& graph, const std::vector<Path>& paths,
                                      int band) {
  const Grid& grid = problem.grid();
  const int across = graph.across(), down = graph.down();
  std::vector<char> crossed(static_cast<std::size_t>(graph.cluster_count()), 0);
  for (const Path& path : paths)
    for (Cell c : path) crossed[static_cast<std::size_t>(graph.cluster_of(grid, c))] = 1;
  ops::VisitedSet fence(grid.size(), grid.width());
  fence.fill();
  const int r = band - 1;
  for (int ky = 0; ky < down; ++ky)
    for (int kx = 0; kx < across; ++kx) {
      bool near = false;
      for (int y = std::max(0, ky - r); y <= std::min(down - 1, ky + r) && !near; ++y)
        for (int x = std::max(0, kx - r); x <= std::min(across - 1, kx + r) && !near; ++x)
          near = crossed[static_cast<std::size_t>(y * across + x)];
      if (!near) continue;
      const detail::Box box = graph.box(ky * across + kx);
      for (int y = box.y0; y <= box.y1; ++y)
        for (int x = box.x0; x <= box.x1; ++x) fence.erase(grid.index(x, y));
    }
  return fence;
}

// What a colony's corridor phase hands its grid colony.
struct CorridorLead {
  std::size_t moves = 0;  // the shortest path's (0 when the phase is off or found no route)
  std::optional<ops::VisitedSet> fence;  // with corridor_band
};

// A colony's corridor phase: offers the corridor's paths, improved as best paths, to `rec`
// before the first row; with corridor_band, the fence around them all.
template <class Field, class Pipeline>
CorridorLead lead_with_corridor(const Problem& problem, const Params& p, Rng& rng, Field& tau, Recorder& rec,
                                Pipeline& pipeline) {
  std::vector<Path> found = corridor_paths(problem, p, tau.levels(), rng, rec);
  if (found.empty()) return {};
  const std::size_t best =
      shortest_improved(found, rec, [&](Path& path) { return pipeline.repair(problem, path, rng, rec); });
  const Path& path = found[best];
  if (p.corridor_handoff == CorridorHandoff::pheromone)
    tau.reinforce(problem.moves(), path, path_length(problem.grid(), path), p.global_rate, p.Q);
  CorridorLead lead{path.size() - 1, std::nullopt};
  // A warm start seeds the search and leaves it free: no fence around a path from before the map changed.
  const bool warm = problem.warm_paths() && !problem.warm_paths()->empty();
  if (p.corridor_band > 0 && !warm)
    lead.fence = corridor_fence(problem, *abstraction(problem.grid(), problem.rule(), p.cluster), found, p.corridor_band);
  return lead;
}

}  // namespace acoga::algorithms
