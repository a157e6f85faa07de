#include <gtest/gtest.h>

#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/pheromone_update.hpp"
#include "acoga/problem.hpp"

using namespace acoga;

TEST(PheromoneField, LocalUpdateIsThesisEquationSixAndClamps) {
  ops::PheromoneField tau(4, {0.1, 0.05, 1.0});
  EXPECT_DOUBLE_EQ(tau.get(0, 3), 0.1);
  tau.set(0, 3, 0.9);
  tau.local_update(0, 3, 0.5);
  EXPECT_DOUBLE_EQ(tau.get(0, 3), 0.5 * 0.9 + 0.5 * 0.1);
  tau.set(1, 0, 7.0);
  EXPECT_DOUBLE_EQ(tau.get(1, 0), 1.0);  // tau_max
  tau.set(1, 0, 0.0);
  EXPECT_DOUBLE_EQ(tau.get(1, 0), 0.05);  // tau_min
}

TEST(PheromoneField, ReinforceIsThesisEquationsSevenAndEight) {
  const Grid g(3, 1);
  const MoveTable moves(g, DiagonalRule::always);
  ops::PheromoneField tau(3, {0.1, 1e-6, 10});
  tau.reinforce(moves, Path{0, 1, 2}, 2.0, 0.5, 1.0);
  EXPECT_DOUBLE_EQ(tau.get(0, 0), 0.5 * 0.1 + 0.5 * (1.0 / 2.0));
  EXPECT_DOUBLE_EQ(tau.get(1, 0), 0.5 * 0.1 + 0.5 * (1.0 / 2.0));
  EXPECT_DOUBLE_EQ(tau.get(1, 4), 0.1);  // the reverse move is its own value
  EXPECT_DOUBLE_EQ(tau.get(2, 4), 0.1);
}

TEST(PheromoneField, LazyEvaporationEqualsEagerEvaporation) {
  const Grid g(4, 1);
  const MoveTable moves(g, DiagonalRule::always);
  ops::PheromoneField lazy(4, {1.0, 1e-300, 1e300});
  double eager = 1.0, eager_other = 1.0;
  for (int it = 0; it < 2000; ++it) {  // long enough to fold the scale back in several times
    lazy.evaporate_all(0.3);
    eager *= 0.7;
    eager_other *= 0.7;
    lazy.deposit(moves, Path{0, 1}, 0.01);
    eager += 0.01;
    ASSERT_NEAR(lazy.get(0, 0), eager, 1e-12 * std::max(1.0, eager));
  }
  EXPECT_DOUBLE_EQ(lazy.get(2, 0), 1e-300);  // decayed to the lower bound and held there
  lazy.evaporate_all(1.0);
  EXPECT_DOUBLE_EQ(lazy.get(0, 0), 1e-300);
}

TEST(PheromoneField, AutomaticLevelsFollowTheLowerBound) {
  const Grid g(10, 10);
  const Problem problem(g, 0, 99, DiagonalRule::always);
  Params p;
  const auto l = ops::resolve_levels(problem, ops::LevelsConfig::of(p));
  const double bound = 9 * sqrt2;
  EXPECT_DOUBLE_EQ(l.tau0, 0.1 / bound);
  EXPECT_DOUBLE_EQ(l.tau_max, 1.0 / (0.5 * bound));
  EXPECT_DOUBLE_EQ(l.tau_min, l.tau_max / 1000);
  p.tau0 = 0.3;
  p.tau_min = 0.2;
  p.tau_max = 0.25;
  const auto fixed = ops::resolve_levels(problem, ops::LevelsConfig::of(p));
  EXPECT_DOUBLE_EQ(fixed.tau0, 0.25);  // tau0 is held inside the bounds
  p.tau_max = 0;
  p.tau_min = 100;
  EXPECT_THROW(ops::resolve_levels(problem, ops::LevelsConfig::of(p)), InvalidArgument);
}

TEST(AcsUpdate, LocalUpdatePerIterationTouchesEachMoveOnceAtTheEnd) {
  const Grid g(3, 1);
  const Problem problem(g, 0, 2, DiagonalRule::always);
  const ops::Colony colony(problem, 2);
  const ops::Construction none;
  const ops::IterationPaths paths{colony, none, nullptr, 0, nullptr, 0};
  const ops::Move east{0 * 8 + 0}, again{0 * 8 + 0}, next{1 * 8 + 0};
  const ops::Move step1[] = {east, again}, step2[] = {next};
  for (LocalUpdate when : {LocalUpdate::step, LocalUpdate::iteration}) {
    ops::PheromoneField tau(3, {0.1, 1e-6, 10});
    tau.set(0, 0, 0.9);
    tau.set(1, 0, 0.5);
    ops::AcsUpdate update{0.5, 1.0, 1.0, Reinforce::iteration_best, when};
    update.after_step(tau, ops::StepMoves{step1, 2});
    update.after_step(tau, ops::StepMoves{step2, 1});
    if (when == LocalUpdate::step) {  // east twice (two ants took it), then the next move
      EXPECT_DOUBLE_EQ(tau.get(0, 0), 0.5 * (0.5 * 0.9 + 0.05) + 0.05);
      EXPECT_DOUBLE_EQ(tau.get(1, 0), 0.5 * 0.5 + 0.05);
      continue;
    }
    EXPECT_DOUBLE_EQ(tau.get(0, 0), 0.9);  // nothing until the iteration ends
    update.after_iteration(tau, problem.moves(), paths);
    EXPECT_DOUBLE_EQ(tau.get(0, 0), 0.5 * 0.9 + 0.05);  // once, however many ants took it
    EXPECT_DOUBLE_EQ(tau.get(1, 0), 0.5 * 0.5 + 0.05);
    EXPECT_DOUBLE_EQ(tau.get(2, 4), 0.1);
    update.after_iteration(tau, problem.moves(), paths);  // the next iteration starts afresh
    EXPECT_DOUBLE_EQ(tau.get(0, 0), 0.5 * 0.9 + 0.05);
  }
}

// A field too large to fill at once fills blocks of cells as they are covered or written; what
// it reads is what a filled field reads, through get(), values(), the readers of covered cells,
// and across evaporations and a fold of the scale.
TEST(PheromoneField, ALargeFieldFilledOnDemandReadsAsAFilledOne) {
  const Cell n = 100000;  // 3.2 MB of floats: filled on demand
  const ops::PheromoneLevels levels{0.01, 1e-6, 10};
  ops::CompactPheromoneField tau(n, levels);
  EXPECT_FALSE(tau.covers_all());
  EXPECT_FLOAT_EQ(float(tau.get(77777, 3)), 0.01f);  // never touched: tau0
  tau.set(5, 2, 0.5);
  tau.cover(60000);
  EXPECT_FLOAT_EQ(float(tau.exact_reader().row(60000)[4]), 0.01f);
  EXPECT_FLOAT_EQ(float(tau.exact_reader().row(5)[2]), 0.5f);
  for (int i = 0; i < 200; ++i) tau.evaporate_all(0.5);  // folds the scale at least once
  EXPECT_TRUE(tau.covers_all()) << "a fold fills every block first";
  EXPECT_DOUBLE_EQ(tau.get(99999, 0), levels.tau_min);
  const auto v = tau.values();
  ASSERT_EQ(v.rows(), n);
  EXPECT_DOUBLE_EQ(v(5, 2), tau.get(5, 2));
  EXPECT_DOUBLE_EQ(v(77777, 3), levels.tau_min);
}
