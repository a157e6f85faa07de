#include <gtest/gtest.h>

#include "acoga/ops/population.hpp"
#include "acoga/ops/shortcut.hpp"
#include "test_support.hpp"

using namespace acoga;

TEST(Shortcut, CutsDetoursToAnAdjacentLaterCell) {
  const Grid g(5, 5);
  const Problem problem(g, 0, 24, DiagonalRule::always);
  // A detour 1 2 3 8 7: cell 7 = (1,1) is one diagonal move from cell 1 = (0,0).
  Path p = test::serials({1, 2, 3, 8, 7, 13, 19, 25});
  EXPECT_TRUE(ops::Shortcut{}(problem, p));
  EXPECT_EQ(p, test::serials({1, 7, 13, 19, 25}));
  EXPECT_FALSE(ops::Shortcut{}(problem, p)) << "a shortcut path has nothing left to cut";
}

TEST(Shortcut, RespectsTheDiagonalRuleAndKeepsPathsValid) {
  const Grid g = test::drawn({"...", ".#.", "..."});
  const Problem strict(g, 0, 8, DiagonalRule::only_when_no_obstacle);
  const Problem loose(g, 0, 8, DiagonalRule::always);
  // Around the centre obstacle: 1 2 3 6 9. Under `always`, 2 -> 6 cuts the corner: 1 2 6 9.
  Path a = test::serials({1, 2, 3, 6, 9});
  EXPECT_FALSE(ops::Shortcut{}(strict, a));
  Path b = a;
  EXPECT_TRUE(ops::Shortcut{}(loose, b));
  EXPECT_EQ(b, test::serials({1, 2, 6, 9}));
  EXPECT_TRUE(check_path(g, loose.moves(), 0, 8, b));
  EXPECT_LT(path_length(g, b), path_length(g, a));
}

TEST(Shortcut, NeverLengthensAPathOnRandomWalks) {
  const Grid g = test::drawn({"..........", "..##......", "..#....##.", ".......#..", "....##....",
                              "...###....", "..........", ".#.....##.", ".#......#.", ".........."});
  for (DiagonalRule rule : all_diagonal_rules) {
    const Problem problem(g, 0, 99, rule);
    Rng rng(2);
    for (Path p : ops::initial_population(problem, 30, rng)) {
      const double before = path_length(g, p);
      ops::Shortcut{}(problem, p);
      EXPECT_TRUE(check_path(g, problem.moves(), 0, 99, p));
      EXPECT_LE(path_length(g, p), before);
    }
  }
}
