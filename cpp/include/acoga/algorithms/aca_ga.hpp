// ACA-GA (thesis 4.3.2): the ant colony with a crossover step after each iteration's
// construction.
#pragma once

#include <utility>

#include "acoga/algorithms/aca.hpp"
#include "acoga/ops/colony.hpp"
#include "acoga/ops/crossover.hpp"

namespace acoga::algorithms {

// ACA-GA's step: the iteration's best path is crossed with another path of the iteration drawn at
// random, with probability Pc; a child shorter than the best replaces it as the path the global
// update reinforces.
struct CrossBestWithRandomAnt {
  ops::SinglePointCrossover crossover;
  double rate = 0.8;

  bool operator()(const Problem& problem, ops::Colony& colony, const ops::Construction& c, Path& best,
                  double& best_length, Rng& rng) const {
    if (c.arrived.size() < 2 || !rng.chance(rate)) return false;
    int other = c.arrived[static_cast<std::size_t>(rng.below(c.arrived.size() - 1))];
    if (other == c.best) other = c.arrived.back();  // draw among the arrived ants but the best
    auto children = crossover(best, colony.ant(other).path, rng);
    if (!children) return false;
    bool improved = false;
    for (Path* child : {&children->first, &children->second}) {
      const double len = path_length(problem.grid(), *child);
      if (len < best_length - 1e-9) {
        best = std::move(*child);
        best_length = len;
        improved = true;
      }
    }
    return improved;
  }
};

struct AcaGa {
  // Pc comes with the run's parameters, so the colony is assembled per run.
  void run(const Problem& problem, const Params& p, Rng& rng, RunResult& result,
           ops::PheromoneArray* final_pheromone) const {
    const AntColony<CrossBestWithRandomAnt> colony{{{}, p.crossover_rate}};
    colony.run(problem, p, rng, result, final_pheromone);
  }
};

}  // namespace acoga::algorithms
