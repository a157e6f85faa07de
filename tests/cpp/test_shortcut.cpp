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

TEST(Shortcut, OneObjectReusedGivesWhatFreshOnesGive) {
  // The planners keep one Shortcut a run and its per-cell scratch between calls: every call
  // must leave the scratch as it found it, whatever the path held (repeated cells included).
  const Grid g = test::drawn({"..........", "..##......", "..#....##.", ".......#..", "....##....",
                              "...###....", "..........", ".#.....##.", ".#......#.", ".........."});
  const Problem problem(g, 0, 99, DiagonalRule::only_when_no_obstacle);
  const Grid other(4, 4);
  const Problem small(other, 0, 15, DiagonalRule::always);
  Rng rng(5);
  ops::Shortcut reused;
  std::vector<Path> paths = ops::initial_population(problem, 20, rng);
  Path looped = paths.front();
  looped.insert(looped.begin() + 1, {looped[1], looped[0], looped[1]});  // revisits the start
  paths.push_back(looped);
  for (const Path& p : paths) {
    Path a = p, b = p;
    EXPECT_EQ(reused(problem, a), ops::Shortcut{}(problem, b));
    EXPECT_EQ(a, b);
    Path c = test::serials({1, 2, 3, 7, 6, 10, 11, 16});  // on another grid in between
    Path d = c;
    EXPECT_EQ(reused(small, c), ops::Shortcut{}(small, d));
    EXPECT_EQ(c, d);
  }
}
