#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "acoga/ops/heuristic.hpp"
#include "acoga/ops/transition.hpp"
#include "acoga/problem.hpp"

using namespace acoga;

namespace {
struct Fixture {
  Grid grid{3, 3};
  Problem problem{grid, 4, 8, DiagonalRule::always};  // from the centre to the top-right corner
  ops::PheromoneField tau{grid.size(), {1.0, 1e-6, 1e6}};
};
}  // namespace

TEST(TransitionRule, NoCandidateAndSingleCandidate) {
  Fixture f;
  Rng rng(1);
  const ops::Heuristic eta(ops::heuristic_weights(f.problem, 1, 2));
  const ops::TransitionRule rule{1, 0.5};
  EXPECT_EQ(rule(4, 0, f.tau, f.problem.moves(), eta, rng), -1);
  EXPECT_EQ(rule(4, 1u << 5, f.tau, f.problem.moves(), eta, rng), 5);
}

TEST(TransitionRule, ExploitationTakesTheLargestWeight) {
  Fixture f;
  Rng rng(1);
  const ops::Heuristic eta(ops::heuristic_weights(f.problem, 1, 2));
  const ops::TransitionRule greedy{1, 1.0};
  // Toward the goal (north-east, direction 1) the heuristic is largest.
  for (int i = 0; i < 50; ++i) EXPECT_EQ(greedy(4, 0xff, f.tau, f.problem.moves(), eta, rng), 1);
  // Enough pheromone on west outweighs the heuristic.
  f.tau.set(4, 4, 1e4);
  EXPECT_EQ(greedy(4, 0xff, f.tau, f.problem.moves(), eta, rng), 4);
  // Tabu (masked out) candidates are never chosen.
  EXPECT_EQ(greedy(4, 0xff & ~(1u << 4), f.tau, f.problem.moves(), eta, rng), 1);
}

// Each direction's share of n exploiting steps among k tied candidates is binomial(n, 1/k); the
// bound is 5 standard deviations, which noise passes (p < 1e-6 per count) and a tie broken by
// direction order (every step the same way) fails by about sqrt(n) standard deviations.
void expect_uniform_over(const std::vector<int>& counts, const std::vector<int>& tied, int n) {
  const double k = double(tied.size()), sd = std::sqrt(n * (1 / k) * (1 - 1 / k));
  int total = 0;
  for (int d = 0; d < 8; ++d) {
    total += counts[d];
    const bool is_tied = std::find(tied.begin(), tied.end(), d) != tied.end();
    if (!is_tied) EXPECT_EQ(counts[d], 0) << "direction " << d;
    else EXPECT_NEAR(counts[d], n / k, 5 * sd) << "direction " << d;
  }
  EXPECT_EQ(total, n);
}

TEST(TransitionRule, ExploitationBreaksTiesUniformlyAtRandom) {
  Fixture f;
  Rng rng(3);
  const ops::TransitionRule greedy{1, 1.0};
  const int n = 16000;
  // beta = 0 on an untouched field: all eight moves weigh tau0.
  const ops::Heuristic flat = ops::make_heuristic(f.problem, 1, 0);
  std::vector<int> counts(8, 0);
  for (int i = 0; i < n; ++i) ++counts[static_cast<std::size_t>(greedy(4, 0xff, f.tau, f.problem.moves(), flat, rng))];
  expect_uniform_over(counts, {0, 1, 2, 3, 4, 5, 6, 7}, n);
  // With the heuristic and the goal (north-east) tabu, east and north are equally near it.
  const ops::Heuristic eta = ops::make_heuristic(f.problem, 1, 2);
  std::fill(counts.begin(), counts.end(), 0);
  for (int i = 0; i < n; ++i)
    ++counts[static_cast<std::size_t>(greedy(4, 0xff & ~(1u << 1), f.tau, f.problem.moves(), eta, rng))];
  expect_uniform_over(counts, {0, 2}, n);
}

TEST(TransitionRule, ExplorationDrawsInProportionToTauAlphaEtaBeta) {
  Fixture f;
  Rng rng(2);
  const ops::Heuristic eta(ops::heuristic_weights(f.problem, 1, 0));  // beta = 0: eta^beta = 1
  f.tau.set(4, 0, 1.0);  // east
  f.tau.set(4, 2, 3.0);  // north
  const ops::TransitionRule roulette{2.0, 0.0};  // weights 1 and 9
  const std::uint8_t candidates = (1u << 0) | (1u << 2);
  int north = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) north += roulette(4, candidates, f.tau, f.problem.moves(), eta, rng) == 2;
  EXPECT_NEAR(double(north) / n, 0.9, 0.01);
}

TEST(Heuristic, EtaIsCOverDistanceToGoalWithTheGoalAtHalfACell) {
  Fixture f;
  const Eigen::VectorXd w = ops::heuristic_weights(f.problem, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(w[8], 2.0 / 0.5);                 // the goal
  EXPECT_DOUBLE_EQ(w[5], 2.0 / 1.0);                 // one below the goal
  EXPECT_DOUBLE_EQ(w[0], 2.0 / (2 * std::sqrt(2.0)));  // the opposite corner
  const Eigen::VectorXd flat = ops::heuristic_weights(f.problem, 2.0, 0.0);
  EXPECT_TRUE((flat.array() == 1.0).all());
}

TEST(Heuristic, WeightsAreTheElementWiseDefinitionBitForBit) {
  const Grid g(13, 7);
  const Problem problem(g, 0, g.index(9, 4), DiagonalRule::always);
  for (double beta : {0.0, 0.5, 1.0, 2.0, 2.5, 5.0, 7.3, 16.0, 17.0}) {
    const Eigen::VectorXd w = ops::heuristic_weights(problem, 3.0, beta);
    ASSERT_EQ(w.size(), g.size());
    for (Cell c = 0; c < g.size(); ++c) {
      const double dx = g.x_of(c) - 9, dy = g.y_of(c) - 4;
      EXPECT_EQ(w[c], ops::heuristic_weight(dx * dx + dy * dy, 3.0, beta)) << "beta " << beta << " cell " << c;
      // Products or pow, the weight is (C / d)^beta to within the products' rounding.
      const double exact = std::pow(3.0 / std::max(std::hypot(dx, dy), ops::goal_distance_floor), beta);
      EXPECT_NEAR(w[c], exact, 8 * beta * std::numeric_limits<double>::epsilon() * exact) << "beta " << beta << " cell " << c;
    }
  }
}

// Lazy weights, once a cell is covered, equal the whole map's weights bit for bit on its row and
// the rows beside it, however the band grew.
TEST(Heuristic, LazyWeightsAreTheFullOnesWhereverTheAntsCameNear) {
  const Grid g(23, 61);
  const Problem problem(g, 0, g.index(17, 40), DiagonalRule::always);
  const Eigen::VectorXd full = ops::heuristic_weights(problem, 1.5, 5.0);
  Rng rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    ops::Heuristic lazy = ops::Heuristic::lazy(problem, 1.5, 5.0);
    for (int k = 0; k < 30; ++k) {
      const Cell c = static_cast<Cell>(rng.below(static_cast<std::uint64_t>(g.size())));
      lazy.cover(c);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (g.contains(g.x_of(c) + dx, g.y_of(c) + dy)) {
            const Cell n = g.index(g.x_of(c) + dx, g.y_of(c) + dy);
            ASSERT_EQ(lazy[n], full[n]) << "cell " << c << " neighbour " << n;
          }
    }
  }
}

TEST(Heuristic, BetaZeroIsUniformAndChoosesAsWeightsOfOneDo) {
  Fixture f;
  const ops::Heuristic uniform = ops::make_heuristic(f.problem, 1, 0);
  EXPECT_TRUE(uniform.is_uniform());
  EXPECT_EQ(uniform.data(), nullptr);
  EXPECT_EQ(uniform[3], 1.0);
  ops::Heuristic weighted = ops::make_heuristic(f.problem, 1, 2);
  EXPECT_FALSE(weighted.is_uniform());
  weighted.cover(5);  // a run's weights are computed where its ants go
  EXPECT_EQ(weighted[5], 1.0);  // C / 1, squared
  // The rule without the heuristic draws as it does with every weight 1.
  const ops::Heuristic ones(Eigen::VectorXd::Ones(f.grid.size()));
  f.tau.set(4, 0, 0.3);
  f.tau.set(4, 2, 2.0);
  const ops::TransitionRule rule{1.5, 0.3};
  Rng a(9), b(9);
  for (int i = 0; i < 2000; ++i)
    ASSERT_EQ(rule(4, 0xff, f.tau, f.problem.moves(), uniform, a), rule(4, 0xff, f.tau, f.problem.moves(), ones, b));
}
