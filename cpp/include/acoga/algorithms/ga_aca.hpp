// GA-ACA (thesis 4.2.2): a GA phase of `generations` generations, whose final population lays
// down the initial pheromone, then the ACA phase of `iterations` iterations.
//
// The initial pheromone is tau0 on every move plus, for each distinct path of the final GA
// population, Q / (k L) on its moves (k distinct paths of lengths L; ga_seeding = split): a move
// on every GA path starts near the level the global update would give the best path (Q / L), a
// move on few of them proportionally lower. The thesis does not say how strongly the GA seeds the
// colony; ga_seeding = each lays Q / L on every distinct path, k times as much.
#pragma once

#include <algorithm>
#include <vector>

#include "acoga/algorithms/colony_search.hpp"
#include "acoga/algorithms/ga.hpp"
#include "acoga/algorithms/pipeline.hpp"

namespace acoga::algorithms {

template <class Field>
void lay_pheromone(Field& tau, const Problem& problem, std::vector<Path> paths, double Q, GaSeeding seeding) {
  std::sort(paths.begin(), paths.end());
  paths.erase(std::unique(paths.begin(), paths.end()), paths.end());
  const double k = seeding == GaSeeding::split ? double(paths.size()) : 1.0;
  for (const Path& path : paths) tau.deposit(problem.moves(), path, Q / (k * path_length(problem.grid(), path)));
}

struct GaAca {
  GeneticAlgorithm ga;
  ColonySearch<> colony;

  // The field is made after the GA phase, so that the GA's population and the field, both large
  // on a large map, are never held at once. Its levels are resolved first: bad ones are refused
  // before the GA runs.
  void run(const Problem& problem, const Params& p, Rng& rng, RunResult& result,
           ops::PheromoneArray* final_pheromone) const {
    const ops::PheromoneLevels levels = ops::resolve_levels(problem, ops::LevelsConfig::of(p));
    Recorder rec(result, p);
    // The GA phase seeds the colony: it does not relay.
    std::vector<Path> population = ga.evolve(problem, p, p.generations, Phase::ga, rng, rec, /*relay=*/false);
    ops::CompactPheromoneField tau(problem.grid().size(), levels);
    if (problem.warm_field()) tau.load(*problem.warm_field());  // a session's kept field, then the GA's deposit
    lay_pheromone(tau, problem, std::move(population), p.Q, p.ga_seeding);
    result.ga_generations = static_cast<int>(result.history.size());  // fewer than asked when stopped early
    // One search in two phases: the GA's generations without a shorter path count towards the
    // colony's stall limit, so a colony seeded with a path that it cannot better stops as soon.
    rec.carry_stall();
    Pipeline<> pipeline(p);
    colony.iterate(problem, p, rng, tau, rec, pipeline);
    result.ants = p.ants;
    if (final_pheromone) *final_pheromone = tau.values();
    if (result.memory.wanted) result.memory.field = tau.touched();
  }
};

}  // namespace acoga::algorithms
