// Simulated annealing (algorithms/sa.hpp): its neighbours, its Metropolis rule and its cooling.
// What every planner is tested for (valid paths under every rule, seeds, threads) loops over the
// registry in the other tests.
#include <gtest/gtest.h>

#include "acoga/algorithms/sa.hpp"
#include "acoga/io/movingai.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
// The moves alone: no improvement step shortens what a move proposes.
Params bare(double temperature) {
  Params p = preset("thesis");
  p.iterations = 40;
  p.sa_moves = 10;
  p.sa_temperature = temperature;
  return p;
}

// The current path's length at each row, from the snapshots (each holds the current path alone).
std::vector<double> current_lengths(const Problem& problem, const Params& p, std::uint64_t seed) {
  PlanOptions options;
  options.snapshots.every = 1;
  const PlanOutput out = plan_with(problem, Algorithm::sa, p, seed, options);
  std::vector<double> lengths;
  for (const Snapshot& s : out.result.snapshots.frames) {
    EXPECT_EQ(s.population.size(), 1u);
    lengths.push_back(path_length(problem.grid(), s.population.front()));
  }
  return lengths;
}
}  // namespace

TEST(SimulatedAnnealing, EveryNeighbourIsAValidPathBetweenTheSameEnds) {
  const Grid g = io::read_map(test::repo_path("maps/map05.map"));
  for (DiagonalRule rule : all_diagonal_rules) {
    const Problem problem(g, 5, 95, rule);
    Rng rng(11);
    const Path start = ops::initial_population(problem, 1, rng).front();
    const algorithms::SimulatedAnnealing sa;
    int made = 0;
    for (int i = 0; i < 600; ++i) {
      const auto next = sa.neighbour(problem, start, rng);
      if (!next) continue;
      ++made;
      EXPECT_TRUE(check_path(g, problem.moves(), 5, 95, *next)) << to_string(rule);
    }
    EXPECT_GT(made, 300) << "most moves can be made on an open map";
  }
}

// At temperature 0 a longer neighbour is never accepted: the current path never grows. Hot, the
// Metropolis rule accepts longer ones: over 20 seeds the current path grows in some rows.
TEST(SimulatedAnnealing, MetropolisAcceptsLongerPathsOnlyWhenHot) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  int grew_cold = 0, grew_hot = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto cold = current_lengths(problem, bare(0), seed), hot = current_lengths(problem, bare(1e6), seed);
    ASSERT_EQ(cold.size(), 40u);
    for (std::size_t i = 1; i < cold.size(); ++i) grew_cold += cold[i] > cold[i - 1] + 1e-9;
    for (std::size_t i = 1; i < hot.size(); ++i) grew_hot += hot[i] > hot[i - 1] + 1e-9;
  }
  EXPECT_EQ(grew_cold, 0);
  EXPECT_GT(grew_hot, 20 * 39 / 4) << "hot, a row's current path is longer than the last row's in a quarter of rows at least";
}

// Cooling: with a cooling factor below 1 the late rows accept fewer longer paths than the early
// ones (the current path settles); summed over 20 seeds.
TEST(SimulatedAnnealing, CoolingSettlesTheCurrentPath) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  Params p = bare(5);
  p.sa_cooling = 0.8;
  int early = 0, late = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto l = current_lengths(problem, p, seed);
    for (std::size_t i = 1; i < 10; ++i) early += l[i] > l[i - 1] + 1e-9;
    for (std::size_t i = 31; i < 40; ++i) late += l[i] > l[i - 1] + 1e-9;
  }
  // After 30 rows at 0.8 a row T is 5 * 0.8^30 = 0.006, where a neighbour 0.41 longer (a
  // diagonal for an orthogonal move) passes once in e^68.
  EXPECT_GT(early, 2 * late + 5);
}
