// Simulated annealing in path space (beyond the thesis's four planners; its chapter 2 reviews SA,
// refs [21] and [23]). One current path, from the same first path as the GA's individuals (a
// colony's heuristic walk, or a random walk under ga_init = walk), or from the corridor's path
// when there is a corridor (corridor.hpp). Each history row proposes
// sa_moves neighbours of the current path, each drawn from three moves of the library's own
// operators with equal odds:
//
//   mutation   an interior cell replaced by a free neighbour, the path reconnected (ops/mutation.hpp);
//   insertion  a free cell next to path[i] put after it, the path reconnected through it;
//   deletion   an interior cell removed, its neighbours reconnected (ops/repair.hpp).
//
// Each neighbour goes through the improvement pipeline's `each` stage as every ant's path and GA
// individual does, and is accepted by the Metropolis rule: always when no longer than the
// current path, otherwise with probability exp(-delta / T). The temperature follows a geometric
// schedule, T = sa_temperature * sa_cooling^row, in cells of length (a neighbour changes a path
// by a few cells, whatever its length). The row's shortest neighbour then goes through the
// pipeline's `best` stage (taut, relay) and is offered as the run's best; what that stage makes of
// it becomes the current path when shorter (without the stage, as under the thesis preset, the
// current path moves by the Metropolis rule alone). A history row records that shortest neighbour, the neighbours'
// mean length and how many were valid paths.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "acoga/algorithms/corridor.hpp"
#include "acoga/algorithms/pipeline.hpp"
#include "acoga/algorithms/recorder.hpp"
#include "acoga/ops/colony_population.hpp"
#include "acoga/ops/mutation.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/population.hpp"
#include "acoga/ops/repair.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::algorithms {

struct SimulatedAnnealing {
  ops::Mutation mutation;
  ops::Insertion insert;

  // A neighbour of `path` by one of the three moves, or nothing when the move cannot be made.
  std::optional<Path> neighbour(const Problem& problem, const Path& path, Rng& rng) const {
    const std::size_t n = path.size();
    switch (rng.below(3)) {
      case 0: return mutation(problem, path, rng);
      case 1: {  // insertion
        const Grid& grid = problem.grid();
        const std::size_t i = static_cast<std::size_t>(rng.below(n - 1));
        Cell options[8];
        int k = 0;
        for (int d = 0; d < 8; ++d) {
          const int x = grid.x_of(path[i]) + direction_dx[static_cast<std::size_t>(d)];
          const int y = grid.y_of(path[i]) + direction_dy[static_cast<std::size_t>(d)];
          if (!grid.blocked_at(x, y) && grid.index(x, y) != path[i + 1]) options[k++] = grid.index(x, y);
        }
        if (k == 0) return std::nullopt;
        Path cells(path);
        cells.insert(cells.begin() + static_cast<std::ptrdiff_t>(i) + 1, options[rng.below(static_cast<std::uint64_t>(k))]);
        return ops::reconnect(problem, cells, insert, rng);
      }
      default: {  // deletion
        if (n < 3) return std::nullopt;
        Path cells(path);
        cells.erase(cells.begin() + 1 + static_cast<std::ptrdiff_t>(rng.below(n - 2)));
        return ops::reconnect(problem, cells, insert, rng);
      }
    }
  }

  // SA has no pheromone: `final_pheromone` is left as it is (empty).
  void run(const Problem& problem, const Params& p, Rng& rng, RunResult& result, ops::PheromoneArray*) const {
    const Grid& grid = problem.grid();
    Recorder rec(result, p);
    result.ants = p.sa_moves;
    long long steps = 0;
    std::vector<Path> first = corridor_paths(problem, p, rng, rec);  // draws nothing when off
    const bool led = p.corridor != Corridor::off || !first.empty();  // by the corridor or a warm start
    if (!led)
      first = p.ga_init == GaInit::colony
                  ? ops::ColonyPopulation{}(problem, ops::ColonyWalkConfig::of(p), 1, rng, steps)
                  : ops::initial_population(problem, 1, rng);
    rec.count_steps(steps);
    if (first.empty()) return;
    Pipeline<> pipeline(p);
    std::size_t pick = 0;
    if (led)  // the shortest of the corridor's paths improved, each offered
      pick = shortest_improved(first, rec, [&](Path& path) {
        pipeline.each(problem, path, rng);
        return path_length(grid, path);
      });
    else
      pipeline.each(problem, first.front(), rng);
    Path current = std::move(first[pick]);
    double current_length = path_length(grid, current);
    double temperature = p.sa_temperature;
    Path row_best;
    rec.begin_phase();
    for (int row = 0; row < p.iterations && !rec.budget_spent(); ++row, temperature *= p.sa_cooling) {
      double row_best_length = std::numeric_limits<double>::infinity(), total = 0;
      int valid = 0;
      for (int m = 0; m < p.sa_moves; ++m) {
        std::optional<Path> next = neighbour(problem, current, rng);
        if (!next) continue;
        pipeline.each(problem, *next, rng);
        const double length = path_length(grid, *next);
        ++valid;
        total += length;
        if (length < row_best_length) row_best_length = length, row_best = *next;
        const double delta = length - current_length;
        if (delta <= 0 || (temperature > 0 && rng.uniform() < std::exp(-delta / temperature))) {
          current = std::move(*next);
          current_length = length;
        }
      }
      if (valid > 0) {
        const bool improved = pipeline.best(problem, row_best, row_best_length, rng, rec);
        rec.offer(row_best, row_best_length);
        if (improved && row_best_length < current_length) current = row_best, current_length = row_best_length;
      }
      rec.end_iteration(row_best_length, valid ? total / valid : std::numeric_limits<double>::quiet_NaN(), valid,
                        Phase::ga);
      if (rec.snapshot_due()) rec.snapshot_population({current}, valid ? &row_best : nullptr);
    }
    if (rec.snapshot_pending()) rec.snapshot_population({current}, &row_best);
    if (result.memory.wanted) result.memory.paths = {current};
    result.ga_generations = static_cast<int>(result.history.size());
  }
};

}  // namespace acoga::algorithms
