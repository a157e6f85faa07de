// The connectivity labels that tell an unreachable goal without a reference A*, and the
// grid's derived-data cache they live in.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "acoga/astar.hpp"
#include "acoga/connectivity.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;
using test::random_grid;

namespace {

// Every free pair's label agreement against A*'s reachability, on a sample of pairs.
void expect_labels_agree_with_astar(const Grid& g, DiagonalRule rule, std::mt19937_64& rng, int pairs) {
  const auto labels = components(g, rule);
  std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
  for (int i = 0; i < pairs; ++i) {
    const Cell a = cell(rng), b = cell(rng);
    if (g.blocked(a) || g.blocked(b)) {
      EXPECT_EQ(labels->label(g.blocked(a) ? a : b), 0);
      continue;
    }
    EXPECT_EQ(labels->connected(a, b), shortest_path(g, a, b, rule).reachable())
        << to_string(rule) << " " << a << " -> " << b;
  }
}

PlanOptions no_reference() {
  PlanOptions o;
  o.reference = false;
  return o;
}

}  // namespace

TEST(Connectivity, LabelsAgreeWithAStarOnRandomMapsUnderEveryRule) {
  std::mt19937_64 rng(20261221);
  for (DiagonalRule rule : all_diagonal_rules)
    for (double density : {0.2, 0.35, 0.45}) {
      const Grid g = random_grid(23, 17, density, rng);
      expect_labels_agree_with_astar(g, rule, rng, 150);
    }
}

TEST(Connectivity, TheCornerRuleSplitsOrJoinsComponents) {
  // Two free cells touching only at a corner: one component when diagonals may pass the
  // blocked corners, two otherwise.
  const Grid g = test::drawn({".#", "#."});
  EXPECT_TRUE(components(g, DiagonalRule::always)->connected(1, 2));
  EXPECT_FALSE(components(g, DiagonalRule::if_at_most_one_obstacle)->connected(1, 2));
  EXPECT_FALSE(components(g, DiagonalRule::only_when_no_obstacle)->connected(1, 2));
  EXPECT_FALSE(components(g, DiagonalRule::never)->connected(1, 2));
  EXPECT_EQ(components(g, DiagonalRule::never)->count(), 2);
}

TEST(Connectivity, AChangedGridIsLabelledAgain) {
  std::mt19937_64 rng(7);
  for (DiagonalRule rule : all_diagonal_rules) {
    Grid g = random_grid(19, 19, 0.3, rng);
    const auto before = components(g, rule);
    EXPECT_EQ(components(g, rule), before);  // kept: the same labels for the next query
    std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
    for (int step = 0; step < 40; ++step) {
      const Cell c = cell(rng);
      g.set_blocked(c, !g.blocked(c));
      expect_labels_agree_with_astar(g, rule, rng, 20);
    }
    EXPECT_NE(components(g, rule), before);
  }
}

TEST(Connectivity, ACopyOfAGridDerivesItsOwn) {
  Grid g = test::drawn({"..#..", "..#..", "..#.."});
  const Grid copy = g;
  g.set_blocked(2, false);  // opens the wall's bottom cell in g only
  EXPECT_TRUE(components(g, DiagonalRule::never)->connected(0, 4));
  EXPECT_FALSE(components(copy, DiagonalRule::never)->connected(0, 4));
  EXPECT_NE(move_table(g, DiagonalRule::never), move_table(copy, DiagonalRule::never));
}

TEST(Connectivity, APlanWithoutAReferenceTellsUnreachableFromTheLabels) {
  const Grid g = test::drawn({"..#..", "..#..", "..#.."});
  for (const AlgorithmSpec& a : registry()) {
    const RunResult r = plan_with(g, 0, 4, DiagonalRule::only_when_no_obstacle, a.id, test::quick_params(4, 3, 2), 1,
                                  no_reference()).result;
    EXPECT_EQ(r.status, Status::unreachable) << a.name;
    EXPECT_TRUE(std::isnan(r.optimal_length));
    EXPECT_EQ(r.reference_seconds, 0.0);
    EXPECT_EQ(r.reference_cpu_seconds, 0.0);
  }
}

TEST(Connectivity, TheReferenceChangesNothingARunComputes) {
  const Grid g = io::read_map(test::repo_path("maps/map03.map"));
  for (const AlgorithmSpec& a : registry())
    for (std::uint64_t seed : {0u, 1u, 2u}) {
      const Params p = test::quick_params(6, 5, 3);
      const RunResult on = plan_with(g, 0, g.size() - 1, DiagonalRule::always, a.id, p, seed).result;
      const RunResult off = plan_with(g, 0, g.size() - 1, DiagonalRule::always, a.id, p, seed, no_reference()).result;
      EXPECT_EQ(on.path, off.path) << a.name << " seed " << seed;
      EXPECT_EQ(on.history, off.history) << a.name << " seed " << seed;
      EXPECT_TRUE(std::isfinite(on.optimal_length));
      EXPECT_TRUE(std::isnan(off.optimal_length));
      EXPECT_GE(on.reference_seconds, 0.0);
    }
}

TEST(Connectivity, PlanManyWithoutAReferenceIsPlanRunByRun) {
  const Grid g = io::read_map(test::repo_path("maps/map02.map"));
  const Params p = test::quick_params(5, 4, 2);
  const auto many = plan_many(g, 0, g.size() - 1, DiagonalRule::always, Algorithm::aca, p, test::seeds(4), 2, no_reference());
  for (std::size_t i = 0; i < many.size(); ++i) {
    const RunResult one = plan_with(g, 0, g.size() - 1, DiagonalRule::always, Algorithm::aca, p, i, no_reference()).result;
    EXPECT_EQ(many[i].result.path, one.path);
    EXPECT_TRUE(std::isnan(many[i].result.optimal_length));
  }
}
