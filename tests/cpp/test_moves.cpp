// Each diagonal rule on hand-made corner cases: a diagonal from the bottom-left cell (index 0)
// to the cell up-right (index 4) of a 3 x 3 grid, with 0, 1 or 2 of the cells beside it blocked.
#include <gtest/gtest.h>

#include "acoga/moves.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
constexpr int NE = 1;

bool diagonal_ok(const Grid& g, DiagonalRule rule) { return MoveTable(g, rule).allows(0, NE); }
}  // namespace

TEST(MoveTable, DiagonalRulesWithNoCellBesideBlocked) {
  const Grid g = test::drawn({"...", "...", "..."});
  EXPECT_TRUE(diagonal_ok(g, DiagonalRule::always));
  EXPECT_TRUE(diagonal_ok(g, DiagonalRule::if_at_most_one_obstacle));
  EXPECT_TRUE(diagonal_ok(g, DiagonalRule::only_when_no_obstacle));
  EXPECT_FALSE(diagonal_ok(g, DiagonalRule::never));
}

TEST(MoveTable, DiagonalRulesWithOneCellBesideBlocked) {
  for (const Grid& g : {test::drawn({"...", "#..", "..."}), test::drawn({"...", "...", ".#."})}) {
    EXPECT_TRUE(diagonal_ok(g, DiagonalRule::always));
    EXPECT_TRUE(diagonal_ok(g, DiagonalRule::if_at_most_one_obstacle));
    EXPECT_FALSE(diagonal_ok(g, DiagonalRule::only_when_no_obstacle));
    EXPECT_FALSE(diagonal_ok(g, DiagonalRule::never));
  }
}

TEST(MoveTable, DiagonalRulesWithBothCellsBesideBlocked) {
  const Grid g = test::drawn({"...", "#..", ".#."});
  EXPECT_TRUE(diagonal_ok(g, DiagonalRule::always));
  EXPECT_FALSE(diagonal_ok(g, DiagonalRule::if_at_most_one_obstacle));
  EXPECT_FALSE(diagonal_ok(g, DiagonalRule::only_when_no_obstacle));
  EXPECT_FALSE(diagonal_ok(g, DiagonalRule::never));
}

TEST(MoveTable, NoMoveIntoOrOutOfObstaclesOrOffTheMap) {
  const Grid g = test::drawn({"...", ".#.", "..."});
  for (DiagonalRule rule : all_diagonal_rules) {
    const MoveTable m(g, rule);
    EXPECT_EQ(m.mask(4), 0) << "blocked centre has no moves";
    for (int d = 0; d < 8; ++d) {
      if (m.allows(0, d)) {
        EXPECT_NE(m.neighbor(0, d), 4);
      }
    }
    // The bottom-left corner cannot move west, south-west or south.
    EXPECT_FALSE(m.allows(0, 4));
    EXPECT_FALSE(m.allows(0, 5));
    EXPECT_FALSE(m.allows(0, 6));
  }
  // Orthogonal moves do not depend on the rule.
  EXPECT_TRUE(MoveTable(g, DiagonalRule::never).allows(0, 0));
  EXPECT_TRUE(MoveTable(g, DiagonalRule::never).allows(0, 2));
}

TEST(MoveTable, DegreeOnOpenGrid) {
  const Grid g(3, 3);
  EXPECT_EQ(MoveTable(g, DiagonalRule::always).degree(4), 8);
  EXPECT_EQ(MoveTable(g, DiagonalRule::never).degree(4), 4);
  EXPECT_EQ(MoveTable(g, DiagonalRule::always).degree(0), 3);
}

TEST(MoveTable, DirectionBetweenDoesNotWrapRows) {
  const Grid g(3, 3);
  const MoveTable m(g, DiagonalRule::always);
  EXPECT_EQ(m.direction_between(0, 1), 0);
  EXPECT_EQ(m.direction_between(0, 4), 1);
  EXPECT_EQ(m.direction_between(2, 3), -1);  // end of row 0 to start of row 1: not adjacent
  EXPECT_EQ(m.direction_between(0, 2), -1);
}

TEST(DiagonalRule, NamesRoundTripAndUnknownNamesAreListed) {
  for (DiagonalRule r : all_diagonal_rules) EXPECT_EQ(parse_diagonal_rule(to_string(r)), r);
  try {
    parse_diagonal_rule("sometimes");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("only_when_no_obstacle"), std::string::npos);
  }
  EXPECT_EQ(default_diagonal_rule, DiagonalRule::only_when_no_obstacle);
}

TEST(MoveTable, RefreshAroundAChangedCellEqualsABuildFromScratch) {
  std::mt19937_64 rng(7);
  for (DiagonalRule rule : all_diagonal_rules) {
    Grid g = test::random_grid(9, 7, 0.3, rng);
    MoveTable m(g, rule);
    std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
    for (int k = 0; k < 200; ++k) {
      const Cell c = cell(rng);
      g.set_blocked(c, !g.blocked(c));
      m.refresh_around(g, g.x_of(c), g.y_of(c));
      const MoveTable fresh(g, rule);
      for (Cell v = 0; v < g.size(); ++v) ASSERT_EQ(m.mask(v), fresh.mask(v)) << "rule " << to_string(rule) << ", cell " << v;
    }
  }
}
