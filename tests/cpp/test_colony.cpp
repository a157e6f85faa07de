#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "acoga/io/movingai.hpp"
#include "acoga/ops/colony.hpp"
#include "acoga/ops/heuristic.hpp"
#include "acoga/ops/shortcut.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
struct Outcome {
  ops::Construction construction;
  int steps = 0;
};

Outcome construct(ops::Colony& colony, const Problem& problem, DeadEnd policy, std::uint64_t seed, double beta = 2) {
  ops::PheromoneField tau(problem.grid().size(), {0.1, 1e-6, 1});
  ops::Heuristic eta(ops::heuristic_weights(problem, 1, beta));
  Rng rng(seed);
  Outcome r;
  r.construction = colony.construct(ops::TransitionRule{1, 0.2}, tau, eta, policy, rng,
                                    [&](const ops::StepMoves& moves) {
                                      ++r.steps;
                                      EXPECT_LE(moves.size(), std::size_t(colony.size()));
                                    });
  return r;
}
}  // namespace

// With backtracking an ant reaches every reachable goal (it is a depth-first search); dropped
// ants can strand themselves even on an open grid, walled in by their own tabu cells.
TEST(Colony, EveryBacktrackingAntArrivesOnAnOpenGridWithValidSimplePaths) {
  const Grid g(6, 6);
  const Problem problem(g, 0, 35, DiagonalRule::only_when_no_obstacle);
  ops::Colony colony(problem, 10);
  const Outcome r = construct(colony, problem, DeadEnd::backtrack, 1);
  EXPECT_EQ(r.construction.arrived.size(), 10u);
  for (int k : r.construction.arrived) {
    const auto& ant = colony.ant(k);
    EXPECT_TRUE(check_path(g, problem.moves(), 0, 35, ant.path)) << check_path(g, problem.moves(), 0, 35, ant.path).reason;
    EXPECT_DOUBLE_EQ(ant.length, path_length(g, ant.path));
    EXPECT_GE(ant.length, 5 * sqrt2 - 1e-12);
  }
  EXPECT_GE(r.construction.best_length, 5 * sqrt2 - 1e-12);
  EXPECT_DOUBLE_EQ(r.construction.best_length, colony.ant(r.construction.best).length);
}

// A pocket that opens toward the start and leads nowhere: with beta high, ants walk in.
const Grid& trap_map() {
  static const Grid g = test::drawn({
      "........",
      ".######.",
      ".#....#.",
      ".#....#.",
      ".#....#.",
      "........",
      "........",
      "........",
  });
  return g;
}

TEST(Colony, DroppedAntsInDeadEndsDoNotArriveBacktrackingAntsDo) {
  const Grid& g = trap_map();
  const Problem problem(g, g.index(0, 0), g.index(7, 7), DiagonalRule::only_when_no_obstacle);
  ops::Colony drop(problem, 40), back(problem, 40);
  const Outcome dropped = construct(drop, problem, DeadEnd::drop, 3, 6);
  const Outcome backtracked = construct(back, problem, DeadEnd::backtrack, 3, 6);
  EXPECT_LT(dropped.construction.arrived.size(), 40u);
  EXPECT_EQ(backtracked.construction.arrived.size(), 40u);
  for (int k : backtracked.construction.arrived)
    EXPECT_TRUE(check_path(g, problem.moves(), problem.start(), problem.goal(), back.ant(k).path));
  for (int k = 0; k < drop.size(); ++k) {
    if (!drop.ant(k).arrived) {
      EXPECT_NE(drop.ant(k).path.back(), problem.goal());
    }
  }
}

TEST(Colony, NoAntArrivesWhenAllAreDroppedIsNotAnError) {
  // The goal is walled off from the start's corner: every ant ends in a dead end.
  const Grid g = test::drawn({"..#.", "..#.", "###.", "...."});
  const Problem problem(g, g.index(0, 3), g.index(3, 3), DiagonalRule::only_when_no_obstacle);
  ops::Colony colony(problem, 5);
  const Outcome r = construct(colony, problem, DeadEnd::drop, 4);
  EXPECT_TRUE(r.construction.arrived.empty());
  EXPECT_EQ(r.construction.best, -1);
  EXPECT_TRUE(std::isnan(r.construction.mean_length));
}

TEST(Colony, TabuListsAreClearedBetweenIterations) {
  const Grid g(5, 5);
  const Problem problem(g, 0, 24, DiagonalRule::always);
  ops::Colony colony(problem, 4);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Outcome r = construct(colony, problem, DeadEnd::backtrack, seed);
    EXPECT_EQ(r.construction.arrived.size(), 4u);  // stale tabu bits would strand ants
    for (int k = 0; k < colony.size(); ++k) {
      for (Cell c : colony.ant(k).path) EXPECT_TRUE(colony.ant(k).tabu.contains(c));
    }
  }
}

// refine() keeps each improved path as the ant's step record, not as written-out cells: what
// ant(k), length(k) and for_each_move(k) give afterwards must all be the improved path.
TEST(Colony, RefinedPathsAreWhatTheAntsGiveAfterwards) {
  const Grid g = test::drawn({"..........", "..##......", "..#....##.", ".......#..", "....##....",
                              "...###....", "..........", ".#.....##.", ".#......#.", ".........."});
  const Problem problem(g, 0, 99, DiagonalRule::always);
  ops::Colony colony(problem, 12);
  const Outcome r = construct(colony, problem, DeadEnd::backtrack, 3, 0);  // beta 0: wandering paths
  ASSERT_FALSE(r.construction.arrived.empty());
  std::vector<Path> expected;
  for (int k : r.construction.arrived) {
    Path p = colony.ant(k).path;
    // An improvement that cuts the path to its loop-free shortcut, and says whether it changed.
    ops::Shortcut{}(problem, p);
    expected.push_back(p);
  }
  int changed = 0;
  const ops::Construction c = colony.refine(r.construction, [&](Path& p) {
    const std::size_t before = p.size();
    ops::Shortcut{}(problem, p);
    changed += p.size() != before;
    return p.size() != before;
  });
  EXPECT_GT(changed, 0) << "the test needs paths the shortcut changes";
  for (std::size_t i = 0; i < c.arrived.size(); ++i) {
    const int k = c.arrived[i];
    EXPECT_EQ(colony.ant(k).path, expected[i]);
    EXPECT_DOUBLE_EQ(colony.length(k), path_length(g, expected[i]));
    Path walked{problem.start()};
    colony.for_each_move(k, [&](Cell from, int d) {
      EXPECT_EQ(from, walked.back());
      walked.push_back(problem.moves().neighbor(from, d));
    });
    EXPECT_EQ(walked, expected[i]);
    EXPECT_TRUE(check_path(g, problem.moves(), 0, 99, colony.ant(k).path).valid);
  }
  EXPECT_DOUBLE_EQ(c.best_length, path_length(g, expected[static_cast<std::size_t>(
                                                     std::find(c.arrived.begin(), c.arrived.end(), c.best) -
                                                     c.arrived.begin())]));
}

// An improved path may have more moves than the walk it replaces (orthogonal moves for diagonal
// ones): the ant's step record grows to hold it (under AddressSanitizer, a write past its end fails).
TEST(Colony, ARefinedPathWithMoreMovesThanTheWalkIsKeptWhole) {
  const Grid g(10, 10);
  const Problem problem(g, 0, 90, DiagonalRule::always);
  ops::Colony colony(problem, 3);
  const Outcome r = construct(colony, problem, DeadEnd::backtrack, 5, 4);  // beta 4: near-straight walks
  ASSERT_FALSE(r.construction.arrived.empty());
  Path snake;  // row by row, alternating direction: 99 moves, a valid path from 0 to 90
  for (int y = 0; y < 10; ++y)
    for (int i = 0; i < 10; ++i) snake.push_back(g.index(y % 2 == 0 ? i : 9 - i, y));
  ASSERT_EQ(snake.back(), Cell(90)) << "the snake must end at the goal";
  ASSERT_TRUE(check_path(g, problem.moves(), 0, 90, snake).valid);
  for (int k : r.construction.arrived) ASSERT_LT(colony.ant(k).path.size(), snake.size() / 2);
  const ops::Construction c = colony.refine(r.construction, [&](Path& p) { return p = snake, true; });
  for (int k : c.arrived) {
    EXPECT_EQ(colony.ant(k).path, snake);
    EXPECT_DOUBLE_EQ(colony.length(k), 99.0);
  }
}

// On a 512 x 512 map of rooms, greedy ants search room after room: with DeadEnd::share the
// first ant to exhaust a room closes it to the others, and the colony takes a fraction of the
// steps. Every path is still valid; closing may cut an ant off (it is then dropped), but not most.
TEST(Colony, SharedDeadEndsSpareTheOtherAntsTheRoomsAlreadySearched) {
  const Grid g = io::read_map(test::repo_path("maps/benchmarks/movingai/64room_005.map"));
  const auto scen = io::read_scenarios(test::repo_path("maps/benchmarks/movingai/64room_005.map.scen"));
  const Problem problem(g, scen[1500].start_cell(g), scen[1500].goal_cell(g), DiagonalRule::only_when_no_obstacle);
  long long shared_steps = 0, own_steps = 0;
  std::size_t arrived = 0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) {
    ops::Colony own(problem, 10), shared(problem, 10);
    own_steps += construct(own, problem, DeadEnd::backtrack, seed, 5).construction.steps;
    const Outcome s = construct(shared, problem, DeadEnd::share, seed, 5);
    shared_steps += s.construction.steps;
    arrived += s.construction.arrived.size();
    for (int k : s.construction.arrived)
      EXPECT_TRUE(check_path(g, problem.moves(), problem.start(), problem.goal(), shared.ant(k).path)) << "seed " << seed;
  }
  EXPECT_GT(arrived, 15u) << "of 30 ants";
  EXPECT_LT(shared_steps, own_steps / 2) << shared_steps << " against " << own_steps;
}

// A walk limit drops the ants still walking after that many synchronous steps, and lifts with 0.
TEST(Colony, WalkLimitDropsTheAntsStillWalking) {
  const Grid g(12, 12);
  const Problem problem(g, 0, g.size() - 1, DiagonalRule::always);
  ops::Colony colony(problem, 20);
  colony.limit_walks(5);  // 11 moves at the least: nobody arrives
  Outcome r = construct(colony, problem, DeadEnd::backtrack, 2);
  EXPECT_TRUE(r.construction.arrived.empty());
  EXPECT_EQ(r.steps, 5);
  EXPECT_EQ(r.construction.walks, 20);
  EXPECT_EQ(r.construction.cut, 20);
  colony.limit_walks(0);
  r = construct(colony, problem, DeadEnd::backtrack, 2);
  EXPECT_EQ(r.construction.arrived.size(), 20u);
  EXPECT_EQ(r.construction.walks, 20);
  EXPECT_EQ(r.construction.cut, 0);
}

// Only the walk limit's stop counts as a cut: an ant dropped by the constructor's max_steps, or
// in a dead end, is not one; and the walks of a construction are its ants.
TEST(Colony, OnlyTheWalkLimitCutsWalks) {
  const Grid g(12, 12);
  const Problem problem(g, 0, g.size() - 1, DiagonalRule::always);
  ops::Colony capped(problem, 7, 4);
  Outcome r = construct(capped, problem, DeadEnd::backtrack, 3);
  EXPECT_TRUE(r.construction.arrived.empty());
  EXPECT_EQ(r.construction.walks, 7);
  EXPECT_EQ(r.construction.cut, 0);
  ops::Colony colony(problem, 7);
  colony.limit_walks(14);  // 11 moves at the least: some arrive, the wanderers are cut
  r = construct(colony, problem, DeadEnd::backtrack, 3);
  EXPECT_EQ(r.construction.cut + static_cast<long long>(r.construction.arrived.size()), 7);
}

// A fence (the corridor's band) closes its cells to every ant under every dead-end policy, from
// every construction on: on an open grid fenced down to a two-row strip, every arriving path
// stays in the strip, and backtracking ants all arrive (the strip connects start and goal).
TEST(Colony, NoAntEntersAFencedCellUnderAnyDeadEndPolicy) {
  const Grid g(12, 8);
  ops::VisitedSet fence(g.size(), g.width());
  fence.fill();
  for (int x = 0; x < 12; ++x)
    for (int y = 0; y < 2; ++y) fence.erase(g.index(x, y));
  const Problem problem(g, g.index(0, 0), g.index(11, 1), DiagonalRule::always);
  for (DeadEnd policy : {DeadEnd::drop, DeadEnd::backtrack, DeadEnd::share}) {
    ops::Colony colony(problem, 8);
    colony.fence(&fence);
    for (std::uint64_t seed : {1u, 2u}) {  // the second construction starts from the fence again
      const Outcome r = construct(colony, problem, policy, seed);
      if (policy != DeadEnd::drop) {
        EXPECT_EQ(r.construction.arrived.size(), 8u) << static_cast<int>(policy);
      }
      EXPECT_FALSE(r.construction.arrived.empty()) << static_cast<int>(policy);
      for (int k : r.construction.arrived)
        for (Cell c : colony.ant(k).path) EXPECT_LT(g.y_of(c), 2) << static_cast<int>(policy);
    }
  }
  // Unfenced, the same ants leave the strip.
  ops::Colony free_colony(problem, 8);
  bool left = false;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Outcome r = construct(free_colony, problem, DeadEnd::backtrack, seed);
    for (int k : r.construction.arrived)
      for (Cell c : free_colony.ant(k).path) left = left || g.y_of(c) >= 2;
  }
  EXPECT_TRUE(left);
}
