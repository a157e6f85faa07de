// The genetic algorithm (thesis 4.1.2): an initial population of random walks, then per
// generation fitness, roulette selection (with optional elitism), single-point crossover at a
// shared cell with probability Pc for each pair, and mutation with probability Pm for each
// individual. Every individual stays a valid path throughout: the operators repair or refuse.
// With a corridor (corridor.hpp), the corridor's paths are individuals of the first population.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "acoga/algorithms/corridor.hpp"
#include "acoga/algorithms/pipeline.hpp"
#include "acoga/algorithms/recorder.hpp"
#include "acoga/ops/colony_population.hpp"
#include "acoga/ops/crossover.hpp"
#include "acoga/ops/fitness.hpp"
#include "acoga/ops/mutation.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/population.hpp"
#include "acoga/ops/selection.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::algorithms {

struct GeneticAlgorithm {
  ops::SinglePointCrossover crossover;
  ops::Mutation mutation;

  // Evolves `population` for `generations` generations, recording each as one history row of
  // phase `phase`. Returns the final population. With `relay`, a generation's best that is
  // shorter than any before is relayed (ops/relay.hpp) as the colonies relay theirs; every
  // individual goes through the improvement pipeline (pipeline.hpp) as an ant's path does.
  std::vector<Path> evolve(const Problem& problem, const Params& p, int generations, Phase phase, Rng& rng,
                           Recorder& rec, bool relay) const {
    const Grid& grid = problem.grid();
    long long steps = 0;
    // With a corridor (corridor.hpp) its paths are the first individuals; they are drawn before
    // the population, so that with corridor = off every draw is as it was.
    std::vector<Path> leads = corridor_paths(problem, p, rng, rec);
    std::vector<Path> pop =
        p.ga_init == GaInit::colony
            ? ops::ColonyPopulation{}(problem, ops::ColonyWalkConfig::of(p), p.population, rng, steps)
            : ops::initial_population(problem, p.population, rng);
    rec.count_steps(steps);
    if (!leads.empty()) {
      if (pop.empty()) pop.assign(static_cast<std::size_t>(p.population), leads.front());  // the walks all failed
      leads.resize(std::min(leads.size(), pop.size()));
      std::move(leads.begin(), leads.end(), pop.begin());
    }
    if (pop.empty()) return pop;
    Pipeline<> pipeline(p, relay);
    for (Path& x : pop) pipeline.cut(problem, x);
    for (std::size_t i = 0; i < leads.size(); ++i) rec.offer_before_rows(pop[i], path_length(grid, pop[i]));
    // lengths[i] is pop[i]'s length, measured once a generation after the operators.
    std::vector<double> lengths(pop.size()), fit(pop.size());
    for (std::size_t i = 0; i < pop.size(); ++i) lengths[i] = path_length(grid, pop[i]);
    std::vector<std::size_t> picks, uses;
    std::vector<Path> next;
    std::size_t best_i = 0;  // the last generation's best, for its snapshot
    rec.begin_phase();
    for (int g = 0; g < generations && !rec.budget_spent(); ++g) {
      for (std::size_t i = 0; i < pop.size(); ++i) fit[i] = ops::fitness(lengths[i], pop[i].size());
      // Selection: the elite first, unchanged, then roulette draws for the rest. Each chosen
      // individual is copied except at its last use, where it is moved: on large maps the walks
      // are long, and a second full population would double the memory.
      picks = ops::fittest(fit, static_cast<std::size_t>(p.elitism));
      const std::size_t first = picks.size();
      const ops::RouletteWheel wheel(fit);
      while (picks.size() < pop.size()) picks.push_back(wheel.spin(rng));
      uses.assign(pop.size(), 0);
      for (std::size_t i : picks) ++uses[i];
      next.clear();
      for (std::size_t i : picks) next.push_back(--uses[i] == 0 ? std::move(pop[i]) : pop[i]);
      for (std::size_t i = first; i + 1 < next.size(); i += 2) {
        if (!rng.chance(p.crossover_rate)) continue;
        if (auto children = crossover(next[i], next[i + 1], rng)) {
          next[i] = std::move(children->first);
          next[i + 1] = std::move(children->second);
        }
      }
      for (std::size_t i = first; i < next.size(); ++i) {
        if (rng.chance(p.mutation_rate))
          if (auto mutant = mutation(problem, next[i], rng)) next[i] = std::move(*mutant);
        pipeline.each(problem, next[i], rng);
      }
      pop.swap(next);
      double best = std::numeric_limits<double>::infinity(), total = 0;
      best_i = 0;
      for (std::size_t i = 0; i < pop.size(); ++i) {
        const double len = lengths[i] = path_length(grid, pop[i]);
        total += len;
        if (len < best) best = len, best_i = i;
      }
      // The best individual changed in place: its length and the mean's total follow it.
      pipeline.best(problem, pop[best_i], best, rng, rec, [&](double was, double now) {
        total -= was - now;
        lengths[best_i] = now;
      });
      rec.offer(pop[best_i], best);
      rec.end_iteration(best, total / double(pop.size()), static_cast<int>(pop.size()), phase);
      if (rec.snapshot_due()) rec.snapshot_population(pop, &pop[best_i]);
    }
    if (rec.snapshot_pending()) rec.snapshot_population(pop, &pop[best_i]);
    return pop;
  }

  // The GA has no pheromone: `final_pheromone` is left as it is (empty).
  void run(const Problem& problem, const Params& p, Rng& rng, RunResult& result, ops::PheromoneArray*) const {
    Recorder rec(result, p);
    std::vector<Path> population = evolve(problem, p, p.iterations, Phase::ga, rng, rec, /*relay=*/true);
    if (result.memory.wanted) result.memory.paths = std::move(population);
    result.ga_generations = static_cast<int>(result.history.size());
    result.ants = p.population;
  }
};

}  // namespace acoga::algorithms
