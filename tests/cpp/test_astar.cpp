#include <gtest/gtest.h>

#include <cmath>

#include "acoga/astar.hpp"
#include "acoga/io/movingai.hpp"
#include "test_support.hpp"

using namespace acoga;

TEST(AStar, OpenGridOctileDistance) {
  const Grid g(10, 10);
  const auto sp = shortest_path(g, 0, 99, DiagonalRule::only_when_no_obstacle);
  EXPECT_NEAR(sp.length, 9 * sqrt2, 1e-12);
  EXPECT_EQ(sp.path.front(), 0);
  EXPECT_EQ(sp.path.back(), 99);
  EXPECT_NEAR(shortest_path(g, 0, 99, DiagonalRule::never).length, 18.0, 1e-12);
  EXPECT_NEAR(shortest_path(g, 0, 27, DiagonalRule::always).length, 5 + 2 * sqrt2, 1e-12);
}

TEST(AStar, StartEqualsGoal) {
  const Grid g(3, 3);
  const auto sp = shortest_path(g, 4, 4);
  EXPECT_EQ(sp.length, 0.0);
  EXPECT_EQ(sp.path, (Path{4}));
}

TEST(AStar, UnreachableGoalIsAResultNotAnError) {
  const Grid g = test::drawn({"..#..", "..#..", "..#.."});
  const auto sp = shortest_path(g, 0, 4);
  EXPECT_FALSE(sp.reachable());
  EXPECT_TRUE(std::isinf(sp.length));
  EXPECT_TRUE(sp.path.empty());
}

TEST(AStar, CornerRuleChangesTheOptimum) {
  // From (1,0) to (1,2) around the obstacle at (1,1); (0,0) is blocked too. Cutting corners,
  // two diagonals do it; without, the way is (2,0), (2,1), (2,2), (1,2).
  const Grid g = test::drawn({"...", ".#.", "#.."});
  const MoveTable always(g, DiagonalRule::always);
  const auto a = shortest_path(g, always, 1, 7);
  const auto b = shortest_path(g, 1, 7, DiagonalRule::only_when_no_obstacle);
  EXPECT_NEAR(a.length, 2 * sqrt2, 1e-12);
  EXPECT_NEAR(b.length, 4.0, 1e-12);
  EXPECT_NEAR(shortest_path(g, 1, 7, DiagonalRule::if_at_most_one_obstacle).length, 2 * sqrt2, 1e-12);
  EXPECT_TRUE(check_path(g, always, 1, 7, a.path));
}

// Expansions count the cells taken off the open list: on an open grid, with ties toward the
// deeper node, just the path's cells; on a walled-off goal, every cell the start reaches.
TEST(AStar, ExpansionsAreTheCellsTakenOffTheOpenList) {
  const Grid open(12, 9);
  for (DiagonalRule rule : all_diagonal_rules) {
    const auto sp = shortest_path(open, open.index(1, 1), open.index(10, 7), rule);
    EXPECT_EQ(sp.expansions, static_cast<long long>(sp.path.size())) << to_string(rule);
  }
  const Grid walled = test::drawn({"...#.", "...#.", "...#."});
  const auto none = shortest_path(walled, walled.index(0, 0), walled.index(4, 0), DiagonalRule::always);
  EXPECT_FALSE(none.reachable());
  EXPECT_EQ(none.expansions, 9);
}

TEST(AStar, StartOrGoalOnObstacleIsAnError) {
  const Grid g = test::drawn({"..", "#."});
  EXPECT_THROW(shortest_path(g, 0, 3), InvalidArgument);
  EXPECT_THROW(shortest_path(g, 3, 0), InvalidArgument);
  EXPECT_THROW(shortest_path(g, 1, 4), InvalidArgument);
}

namespace {

// Every scenario of the file (or every `stride`-th one), under the Moving AI rule.
void expect_scenario_optima(const std::string& map_name, std::size_t stride) {
  const Grid g = io::read_map(test::repo_path("maps/benchmarks/movingai/" + map_name));
  const auto scen = io::read_scenarios(test::repo_path("maps/benchmarks/movingai/" + map_name + ".scen"));
  ASSERT_FALSE(scen.empty());
  const MoveTable moves(g, DiagonalRule::only_when_no_obstacle);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < scen.size(); i += stride) {
    const auto& s = scen[i];
    const Cell a = s.start_cell(g), b = s.goal_cell(g);
    const auto sp = shortest_path(g, moves, a, b);
    if (s.marked_unreachable()) {
      EXPECT_FALSE(sp.reachable()) << map_name << " line " << s.line;
      continue;
    }
    // Older files round sqrt 2 to 5 decimals: about 1e-5 drift per diagonal.
    EXPECT_NEAR(sp.length, s.optimal_length, 1e-3) << map_name << " line " << s.line;
    EXPECT_TRUE(check_path(g, moves, a, b, sp.path)) << map_name << " line " << s.line;
    EXPECT_NEAR(path_length(g, sp.path), sp.length, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

}  // namespace

TEST(AStarMovingAI, Arena) { expect_scenario_optima("arena.map", 1); }
TEST(AStarMovingAI, Den201d) { expect_scenario_optima("den201d.map", 1); }
TEST(AStarMovingAI, Lak507dWithTrees) { expect_scenario_optima("lak507d.map", 1); }
TEST(AStarMovingAI, Rmtst01WithUnreachableLines) { expect_scenario_optima("rmtst01.map", 1); }
TEST(AStarMovingAI, BerlinCrlf) { expect_scenario_optima("Berlin_0_256.map", 10); }
TEST(AStarMovingAI, Maze512) { expect_scenario_optima("maze512-32-9.map", 200); }
