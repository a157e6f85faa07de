#include <gtest/gtest.h>

#include "acoga/astar.hpp"
#include "acoga/ops/population.hpp"
#include "acoga/ops/taut.hpp"
#include "test_support.hpp"

using namespace acoga;

TEST(Taut, PullsAStaircaseOnAnOpenMapToTheOctileDistance) {
  const Grid g(12, 8);
  const Problem problem(g, g.index(0, 0), g.index(11, 5), DiagonalRule::only_when_no_obstacle);
  Path p{g.index(0, 0)};  // east, north, east, north ... then east: 6 + 5 + ... far from taut
  int x = 0, y = 0;
  while (x < 11) {
    p.push_back(g.index(++x, y));
    if (y < 5) p.push_back(g.index(x, ++y));
  }
  EXPECT_TRUE(ops::Taut{}(problem, p));
  EXPECT_TRUE(check_path(g, problem.moves(), problem.start(), problem.goal(), p));
  EXPECT_NEAR(path_length(g, p), octile_distance(g, problem.start(), problem.goal(), problem.rule()), 1e-9);
  EXPECT_FALSE(ops::Taut{}(problem, p)) << "a taut path has nothing left to pull";
}

TEST(Taut, GoesRoundObstaclesAndKeepsPathsValidOnRandomWalks) {
  const Grid g = test::drawn({"..........", "..##......", "..#....##.", ".......#..", "....##....",
                              "...###....", "..........", ".#.....##.", ".#......#.", ".........."});
  for (DiagonalRule rule : all_diagonal_rules) {
    const Problem problem(g, 0, 99, rule);
    const double optimum = shortest_path(g, problem.moves(), 0, 99).length;
    Rng rng(5);
    int pulled = 0;
    for (Path p : ops::initial_population(problem, 40, rng)) {
      const double before = path_length(g, p);
      pulled += ops::Taut{}(problem, p);
      EXPECT_TRUE(check_path(g, problem.moves(), 0, 99, p)) << to_string(rule);
      EXPECT_LE(path_length(g, p), before + 1e-9);
      EXPECT_GE(path_length(g, p), optimum - 1e-9);
    }
    EXPECT_GT(pulled, 30) << "random walks are far from taut";
  }
}

TEST(Taut, AMirroredPathIsPulledToTheMirroredPath) {
  const Grid g = test::drawn({"............", "....#.......", "....#...#...", "........#...", "..##........",
                              "............", "......##....", "............"});
  const Grid m = test::drawn({"............", ".......#....", "...#...#....", "...#........", "........##..",
                              "............", "....##......", "............"});
  const auto mirror = [&](Cell c) { return g.index(g.width() - 1 - g.x_of(c), g.y_of(c)); };
  const Problem problem(g, 0, g.size() - 1, DiagonalRule::only_when_no_obstacle);
  const Problem mirrored(m, mirror(0), mirror(g.size() - 1), DiagonalRule::only_when_no_obstacle);
  Rng rng(8);
  for (Path p : ops::initial_population(problem, 20, rng)) {
    Path q;
    for (Cell c : p) q.push_back(mirror(c));
    ops::Taut{}(problem, p);
    ops::Taut{}(mirrored, q);
    Path back;
    for (Cell c : q) back.push_back(mirror(c));
    EXPECT_EQ(back, p);
  }
}
