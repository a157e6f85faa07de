// The GA's initial population drawn by ants (ga_init = colony, beyond the thesis): the walks of
// one colony on untouched pheromone, so guided by the heuristic alone, instead of uniform random
// walks. On a large map a uniform random walk is a depth-first search of much of the map
// (hundreds of times c*), and its path as long; the ants' walks follow the heuristic and share
// their dead ends (dead_end = share). The ants draw by the roulette only (q0 = 0), so that the
// population is diverse. Rounds are repeated until enough ants arrive; when none does, the
// population is made of random walks, which tell an unreachable goal apart.
#pragma once

#include <vector>

#include "acoga/ops/colony.hpp"
#include "acoga/ops/heuristic.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/population.hpp"
#include "acoga/ops/transition.hpp"
#include "acoga/params.hpp"

namespace acoga::ops {

// The parameters the walks read.
struct ColonyWalkConfig {
  double alpha = 1, beta = 5, C = 1, q0 = 0.9;
  DeadEnd dead_end = DeadEnd::share;
  long long max_steps = 0;
  LevelsConfig levels{};

  static ColonyWalkConfig of(const Params& p) noexcept {
    return {p.alpha, p.beta, p.C, p.q0, p.dead_end, p.max_steps, LevelsConfig::of(p)};
  }
};

struct ColonyPopulation {
  static constexpr int max_rounds = 4;

  // Adds the ants' steps to `steps`.
  std::vector<Path> operator()(const Problem& problem, const ColonyWalkConfig& p, int size, Rng& rng,
                               long long& steps) const {
    Heuristic eta = make_heuristic(problem, p.C, p.beta);
    CompactPheromoneField tau(problem.grid().size(), resolve_levels(problem, p.levels));
    const TransitionRule rule{p.alpha, p.q0};
    const DeadEnd dead_end = p.dead_end == DeadEnd::drop ? DeadEnd::backtrack : p.dead_end;
    Colony colony(problem, size, p.max_steps);
    std::vector<Path> population;
    population.reserve(static_cast<std::size_t>(size));
    for (int round = 0; round < max_rounds && population.size() < static_cast<std::size_t>(size); ++round) {
      const Construction c = colony.construct(rule, tau, eta, dead_end, rng, [](const StepMoves&) {});
      steps += c.steps;
      for (int k : c.arrived)
        if (population.size() < static_cast<std::size_t>(size)) population.push_back(colony.ant(k).path);
    }
    if (population.empty()) return initial_population(problem, size, rng);
    return population;
  }
};

}  // namespace acoga::ops
