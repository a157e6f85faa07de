#include <gtest/gtest.h>

#include <cmath>

#include "acoga/io/movingai.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
// The planners' own search: without the corridor, whose phase would hand them their path before
// the first row (test_abstraction.cpp tests the planners with it).
Params quick() {
  Params p = test::quick_params(10, 15, 5);
  p.corridor = Corridor::off;
  return p;
}
using test::seeds;

void expect_same(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.found_iteration, b.found_iteration);
  EXPECT_TRUE(a.history == b.history);
}
}  // namespace

TEST(Planner, AlgorithmNames) {
  for (Algorithm a : all_algorithms()) EXPECT_EQ(parse_algorithm(to_string(a)), a);
  EXPECT_THROW(parse_algorithm("pso"), InvalidArgument);
}

TEST(Planner, EveryAlgorithmReturnsAValidPathNoShorterThanTheOptimum) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  for (DiagonalRule rule : all_diagonal_rules) {
    const Problem problem(g, 0, 99, rule);
    for (Algorithm a : all_algorithms()) {
      const RunResult r = plan(problem, a, quick(), 1);
      ASSERT_EQ(r.status, Status::solved) << to_string(a);
      EXPECT_TRUE(check_path(g, problem.moves(), 0, 99, r.path));
      EXPECT_GE(r.length, r.optimal_length - 1e-9);
      EXPECT_DOUBLE_EQ(r.length, path_length(g, r.path));
      EXPECT_EQ(r.rule, rule);
      EXPECT_GE(r.found_iteration, 1);
      EXPECT_EQ(r.history.best[static_cast<std::size_t>(r.found_iteration - 1)], r.length);
    }
  }
}

TEST(Planner, HistoryHasOneRowPerIterationAndMarksPhases) {
  const Grid g = io::read_map(test::repo_path("maps/map02.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  const Params p = quick();
  const RunResult aca = plan(problem, Algorithm::aca, p, 0);
  EXPECT_EQ(aca.history.size(), 15u);
  const RunResult ga = plan(problem, Algorithm::ga, p, 0);
  EXPECT_EQ(ga.history.size(), 15u);
  EXPECT_EQ(ga.history.arrived.front(), 10);
  const RunResult hybrid = plan(problem, Algorithm::ga_aca, p, 0);
  ASSERT_EQ(hybrid.history.size(), 20u);
  EXPECT_EQ(hybrid.ga_generations, 5);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(hybrid.history.phase[i], i < 5 ? 0 : 1);
  // Best-so-far never increases.
  for (std::size_t i = 1; i < hybrid.history.size(); ++i) EXPECT_LE(hybrid.history.best[i], hybrid.history.best[i - 1]);
}

// The construction walks are the colony rows' ants, whatever else walked (the relay's legs); a
// planner without a colony walks none. A walk limit below c*'s moves cuts them all.
TEST(Planner, WalksAreTheColonyRowsAnts) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::only_when_no_obstacle);
  Params p = quick();
  p.relay = 2;
  for (Algorithm a : all_algorithms()) {
    const RunResult r = plan(problem, a, p, 4);
    long long colony_rows = 0;
    for (std::size_t i = 0; i < r.history.size(); ++i)
      colony_rows += r.history.phase[i] == static_cast<std::uint8_t>(Phase::aca);
    EXPECT_EQ(r.walks, colony_rows * p.ants) << to_string(a);
    EXPECT_LE(r.walk_steps, r.ant_steps) << to_string(a);
    EXPECT_LE(r.walks_cut, r.walks) << to_string(a);
    EXPECT_EQ(r.walk_steps > 0, r.walks > 0) << to_string(a);
  }
  p.relay = 0;
  p.walk_limit = 0.3;  // bounds the walks once a path is known: at 0.3 times its moves none arrives
  const RunResult aca = plan(problem, Algorithm::aca, p, 4);
  ASSERT_EQ(aca.status, Status::solved);
  const long long after_first = aca.walks - p.ants;
  EXPECT_EQ(aca.walks_cut, after_first);
  p.walk_limit = 0;
  EXPECT_EQ(plan(problem, Algorithm::aca, p, 4).walks_cut, 0);
}

TEST(Planner, SameSeedSameRunOnAnyThreadCount) {
  const Grid g = io::read_map(test::repo_path("maps/map03.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (Algorithm a : all_algorithms()) {
    const auto one = plan_many(problem, a, quick(), seeds(6), 1);
    const auto two = plan_many(problem, a, quick(), seeds(6), 2);
    for (std::size_t i = 0; i < 6; ++i) {
      expect_same(one[i].result, two[i].result);
      expect_same(one[i].result, plan(problem, a, quick(), i));
    }
    EXPECT_FALSE(one[0].result.history == one[1].result.history) << "different seeds, different runs";
  }
}

TEST(Planner, UnreachableGoalAndStartEqualsGoal) {
  const Grid g = test::drawn({"..#..", "..#..", "..#.."});
  const Problem cut(g, 0, 4, DiagonalRule::always);
  for (Algorithm a : all_algorithms()) {
    const RunResult r = plan(cut, a, quick(), 0);
    EXPECT_EQ(r.status, Status::unreachable);
    EXPECT_TRUE(r.path.empty());
    EXPECT_TRUE(std::isinf(r.length));
    const RunResult same = plan(Problem(g, 3, 3), a, quick(), 0);
    EXPECT_EQ(same.status, Status::solved);
    EXPECT_EQ(same.path, Path{3});
    EXPECT_EQ(same.length, 0.0);
  }
}

TEST(Planner, AllAntsDroppedEveryIterationIsNoPathNotAnError) {
  // The greedy first step from (0,0) toward the goal (3,0) is (1,0), a dead end; the way round
  // goes up and over the wall. Exploiting only (q0 = 1) with a strong heuristic, every ant takes
  // that step and is dropped, every iteration.
  const Grid g = test::drawn({"......", ".####.", "..#..."});
  const Problem problem(g, g.index(0, 0), g.index(3, 0), DiagonalRule::only_when_no_obstacle);
  Params p = quick();
  p.dead_end = DeadEnd::drop;
  p.q0 = 1;
  p.beta = 20;
  const RunResult r = plan(problem, Algorithm::aca, p, 0);
  EXPECT_EQ(r.status, Status::no_path);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.history.size(), 15u);
  for (auto n : r.history.arrived) EXPECT_EQ(n, 0);
  EXPECT_NEAR(r.optimal_length, 2 + 5 + 2 + 2, 1e-12);  // up, across, down and back: reachable
  p.dead_end = DeadEnd::backtrack;
  EXPECT_EQ(plan(problem, Algorithm::aca, p, 0).status, Status::solved);
}

TEST(Planner, InvalidParametersAreRefusedBeforeRunning) {
  const Grid g(4, 4);
  const Problem problem(g, 0, 15);
  Params p;
  p.ants = 0;
  EXPECT_THROW(plan(problem, Algorithm::aca, p, 0), InvalidArgument);
  p = Params{};
  p.rho = std::nan("");
  EXPECT_THROW(plan_many(problem, Algorithm::aca, p, seeds(3), 2), InvalidArgument);
}

TEST(Planner, PheromoneModelsAllSolve) {
  const Grid g = io::read_map(test::repo_path("maps/map01.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (const char* model : {"acs", "as", "mmas"}) {
    Params p = quick();
    set_param(p, "pheromone", std::string(model));
    const auto out = plan_with(problem, Algorithm::aca_ga, p, 2, PlanOptions{true});
    EXPECT_EQ(out.result.status, Status::solved) << model;
    EXPECT_EQ(out.pheromone.rows(), g.size());
    EXPECT_TRUE((out.pheromone > 0).all());
  }
}

// The thesis's best-performance index E_O = 0: over 100 seeds, the best of ACA, GA-ACA and
// ACA-GA reaches the exact optimum on every thesis case, with either preset.
TEST(ThesisCases, BestOfTheColoniesReachesTheOptimum) {
  struct Case {
    const char* map;
    int start, goal;
  };
  for (const Case& c : {Case{"map01", 1, 100}, Case{"map02", 1, 100}, Case{"map03", 1, 100}, Case{"map04", 1, 100},
                        Case{"map05", 6, 96}, Case{"map05", 41, 70}}) {
    const Grid g = io::read_map(test::repo_path(std::string("maps/") + c.map + ".map"));
    const Problem problem(g, g.cell_of_serial(c.start), g.cell_of_serial(c.goal), DiagonalRule::always);
    for (const char* name : {"default", "thesis"}) {
      for (Algorithm a : {Algorithm::aca, Algorithm::ga_aca, Algorithm::aca_ga}) {
        double best = INFINITY, optimum = 0;
        for (const auto& o : plan_many(problem, a, preset(name), seeds(100), 2)) {
          best = std::min(best, o.result.length);
          optimum = o.result.optimal_length;
        }
        EXPECT_NEAR(best, optimum, 1e-9) << c.map << " " << c.start << "->" << c.goal << " " << name << " "
                                         << to_string(a);
      }
    }
  }
}

TEST(Planner, AStallLimitEndsEachPhaseAfterThatManyIterationsWithoutABetterPath) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  Params p = quick();
  p.iterations = 400;
  p.stall = 7;
  // GA-ACA with a GA phase that stalls (300 generations asked) and one shorter than the limit.
  for (const int generations : {300, 3})
    for (Algorithm a : all_algorithms()) {
      if (generations == 3 && a != Algorithm::ga_aca) continue;
      p.generations = generations;
      const RunResult r = plan(problem, a, p, 3);
      EXPECT_EQ(r.stopped_by, StopReason::stall) << to_string(a);
      const int rows = static_cast<int>(r.history.size());
      // The last row with a shorter path among the first n.
      const auto last_improvement = [&](int n) {
        int last = 0;
        for (int i = 1; i < n; ++i)
          if (r.history.best[static_cast<std::size_t>(i)] < r.history.best[static_cast<std::size_t>(i - 1)] - 1e-9) last = i;
        return last;
      };
      const int last = last_improvement(rows);
      // The run ended 7 iterations after its last improvement. GA-ACA's colony phase counts on
      // from its GA phase's rows, and runs one iteration at least.
      const int colony_start = a == Algorithm::ga_aca ? r.ga_generations : 0;
      EXPECT_EQ(rows, std::max(last + 1 + 7, colony_start + 1)) << to_string(a) << " " << generations;
      if (a == Algorithm::ga_aca && generations == 3) { EXPECT_EQ(r.ga_generations, 3); }
      if (a == Algorithm::ga_aca && generations == 300) {
        EXPECT_LT(r.ga_generations, 300);  // the GA phase stopped on its own stall
        EXPECT_EQ(r.ga_generations, last_improvement(r.ga_generations) + 1 + 7);
      }
      EXPECT_LT(rows, 400 + 300);
      // Bounded by iterations and a stall alone, the run is still a function of its seed.
      EXPECT_EQ(plan(problem, a, p, 3).history, r.history);
    }
}

TEST(Planner, ATimeLimitStopsARunBetweenIterations) {
  const Grid g(64, 64);
  const Problem problem(g, 0, g.size() - 1, DiagonalRule::always);
  Params p = quick();
  p.iterations = 10000000;
  p.time_limit = 0.05;
  for (Algorithm a : {Algorithm::aca, Algorithm::ga}) {
    const RunResult r = plan(problem, a, p, 1);
    EXPECT_EQ(r.stopped_by, StopReason::time_limit);
    EXPECT_LT(r.history.size(), std::size_t(10000000));
    EXPECT_EQ(r.status, Status::solved);
    EXPECT_LT(r.seconds, 30.0);  // a bound, not a timing: the loop did stop
  }
  p.time_limit = 0;
  p.iterations = 5;
  EXPECT_EQ(plan(problem, Algorithm::aca, p, 1).stopped_by, StopReason::iterations);
}
