#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "acoga/astar.hpp"
#include "acoga/ops/polish.hpp"
#include "acoga/ops/population.hpp"
#include "acoga/ops/tighten.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
const Grid& cluttered() {
  static const Grid g = test::drawn({"..........", "..##......", "..#....##.", ".......#..", "....##....",
                                     "...###....", "..........", ".#.....##.", ".#......#.", ".........."});
  return g;
}
}  // namespace

TEST(Polish, MakesAPathThatFitsInOneWindowExact) {
  const Grid& g = cluttered();
  for (DiagonalRule rule : all_diagonal_rules) {
    const Problem problem(g, 0, 99, rule);
    const double optimum = shortest_path(g, problem.moves(), 0, 99).length;
    Rng rng(3);
    ops::Polish polish;
    polish.window = 16;  // the whole 10 x 10 map
    for (Path p : ops::initial_population(problem, 20, rng)) {
      polish(problem, p, rng);
      ASSERT_TRUE(check_path(g, problem.moves(), 0, 99, p)) << to_string(rule);
      EXPECT_NEAR(path_length(g, p), optimum, 1e-9) << to_string(rule);
    }
  }
}

TEST(Polish, SmallWindowsKeepPathsValidNeverLongerNorBelowTheOptimum) {
  const Grid& g = cluttered();
  for (DiagonalRule rule : all_diagonal_rules)
    for (int window : {2, 3, 4, 5}) {
      const Problem problem(g, 0, 99, rule);
      const double optimum = shortest_path(g, problem.moves(), 0, 99).length;
      Rng rng(11);
      ops::Polish polish;
      polish.window = window;
      int changed = 0;
      for (Path p : ops::initial_population(problem, 30, rng)) {
        const double before = path_length(g, p);
        const bool c = polish(problem, p, rng);
        changed += c;
        ASSERT_TRUE(check_path(g, problem.moves(), 0, 99, p)) << to_string(rule) << " window " << window;
        if (c) EXPECT_LT(path_length(g, p), before - 1e-9);
        else EXPECT_NEAR(path_length(g, p), before, 1e-12);
        EXPECT_GE(path_length(g, p), optimum - 1e-9);
      }
      if (window >= 3) { EXPECT_GT(changed, 15) << "random walks are far from exact in small windows"; }
    }
}

// On an open 4 x 4 box from corner to corner there are C(6, 3) = 20 shortest paths with
// diagonals never allowed; each must come out 1/20 of the time. 4000 draws: each count is
// binomial (n 4000, p 0.05), sd 13.8; a 5 sd band is passed by an unbiased draw all but once
// in 10^5 tests and failed by any path drawn at 1.5 times or 0.5 times its share.
TEST(Polish, DrawsEveryShortestPathOfAWindowEquallyOften) {
  const Grid g(4, 4);
  const Problem problem(g, 0, 15, DiagonalRule::never);
  ops::Polish polish;
  polish.window = 4;
  Rng rng(21);
  std::map<Path, int> seen;
  const int draws = 4000;
  for (int i = 0; i < draws; ++i) {
    Path p{0, 1, 2, 3, 7, 6, 5, 4, 8, 9, 10, 11, 15};  // a snake: 12 moves against 6
    ASSERT_TRUE(polish(problem, p, rng));
    ASSERT_NEAR(path_length(g, p), 6.0, 1e-12);
    ++seen[p];
  }
  ASSERT_EQ(seen.size(), 20u);
  const double expected = draws / 20.0, sd = std::sqrt(draws * 0.05 * 0.95);
  for (const auto& [path, n] : seen) EXPECT_NEAR(n, expected, 5 * sd);
}

TEST(Polish, LeavesAnExactPathAsItIs) {
  const Grid& g = cluttered();
  const Problem problem(g, 0, 99, DiagonalRule::only_when_no_obstacle);
  Path p = shortest_path(g, problem.moves(), 0, 99).path;
  const Path before = p;
  Rng rng(1);
  ops::Polish polish;
  polish.window = 16;
  EXPECT_FALSE(polish(problem, p, rng));
  EXPECT_EQ(p, before);
}

// Tighten remembers the last path it left unchanged and returns at once when handed it again;
// that must be what tightening it afresh would do: the same path, the same answer, the same
// random state afterwards. Random walks, each given four times in a row (tightened each time),
// against a fresh Tighten with a copy of the same generator.
TEST(Tighten, ItsMemoAnswersAsTighteningAfreshWould) {
  const Grid& g = cluttered();
  for (DiagonalRule rule : all_diagonal_rules) {
    const Problem problem(g, 0, 99, rule);
    Params params;
    params.taut_window = 4;  // small windows: paths stay improvable after one pass, so both branches run
    ops::Tighten memo(ops::TightenConfig::of(params));
    Rng rng(5), walks(6);
    int remembered = 0;
    for (Path p : ops::initial_population(problem, 40, walks))
      for (int again = 0; again < 4; ++again) {
        Path fresh_path = p;
        Rng fresh_rng = rng;
        const bool fresh = ops::Tighten(ops::TightenConfig::of(params))(problem, fresh_path, fresh_rng);
        remembered += !fresh;
        EXPECT_EQ(memo(problem, p, rng), fresh) << to_string(rule);
        EXPECT_EQ(p, fresh_path);
        EXPECT_EQ(rng.below(1u << 30), fresh_rng.below(1u << 30)) << "the same draws";
      }
    EXPECT_GT(remembered, 40) << "many paths reach a fixed point and are handed to the memo again";
  }
}
