#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "acoga/astar.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"
#include "acoga/distance_matrix.hpp"
#include "test_support.hpp"

using namespace acoga;


TEST(Path, LengthOfThesisExamples) {
  const Grid g(10, 10);
  // Thesis 4.3.2: both paths are 15.0711 long; crossing them at 45 gives 14.4853 and 15.6569.
  EXPECT_NEAR(path_length(g, test::serials({1, 2, 3, 14, 25, 35, 45, 55, 65, 66, 77, 88, 99, 100})), 15.0711, 1e-4);
  EXPECT_NEAR(path_length(g, test::serials({1, 2, 3, 4, 14, 25, 35, 45, 56, 66, 77, 88, 99, 100})), 15.0711, 1e-4);
  EXPECT_NEAR(path_length(g, test::serials({1, 2, 3, 14, 25, 35, 45, 56, 66, 77, 88, 99, 100})), 14.4853, 1e-4);
  EXPECT_NEAR(path_length(g, test::serials({1, 2, 3, 4, 14, 25, 35, 45, 55, 65, 66, 77, 88, 99, 100})), 15.6569, 1e-4);
  EXPECT_EQ(path_length(g, Path{}), 0.0);
  EXPECT_EQ(path_length(g, Path{5}), 0.0);
}

TEST(Path, OctileDistanceIsTheOpenMapShortestPathLength) {
  const Grid g(10, 10);
  const Cell a = g.index(1, 2), b = g.index(7, 4);  // dx = 6, dy = 2
  EXPECT_EQ(octile_distance(g, a, b, DiagonalRule::always), 4 + 2 * sqrt2);
  EXPECT_EQ(octile_distance(g, b, a, DiagonalRule::only_when_no_obstacle), 4 + 2 * sqrt2);
  EXPECT_EQ(octile_distance(g, a, b, DiagonalRule::never), 8.0);
  EXPECT_EQ(octile_distance(g, a, a, DiagonalRule::always), 0.0);
  // On an open map it is the optimum itself: no path is shorter, one is as short.
  for (DiagonalRule rule : all_diagonal_rules)
    for (Cell c = 0; c < g.size(); ++c)
      EXPECT_NEAR(octile_distance(g, 0, c, rule), shortest_path(g, 0, c, rule).length, 1e-12) << c;
}

TEST(Path, CheckAcceptsAValidPathAndNamesEachDefect) {
  const Grid g = test::drawn({"...", ".#.", "..."});
  const MoveTable m(g, DiagonalRule::only_when_no_obstacle);
  const Cell s = 0, t = 8;
  EXPECT_TRUE(check_path(g, m, s, t, test::serials({1, 2, 3, 6, 9})));
  EXPECT_EQ(check_path(g, m, s, t, Path{}).reason, "path is empty");
  EXPECT_NE(check_path(g, m, s, t, test::serials({2, 3, 6, 9})).reason.find("starts at 2"), std::string::npos);
  EXPECT_NE(check_path(g, m, s, t, test::serials({1, 2, 3, 6})).reason.find("ends at 6"), std::string::npos);
  EXPECT_NE(check_path(g, m, s, t, test::serials({1, 5, 9})).reason.find("obstacle"), std::string::npos);
  EXPECT_NE(check_path(g, m, s, t, test::serials({1, 2, 1, 2, 3, 6, 9})).reason.find("twice"), std::string::npos);
  EXPECT_NE(check_path(g, m, s, t, test::serials({1, 3, 6, 9})).reason.find("not a legal move"), std::string::npos);
  // 2 -> 6 cuts the corner of the centre obstacle: legal under `always` only.
  EXPECT_FALSE(check_path(g, m, s, t, test::serials({1, 2, 6, 9})));
  EXPECT_TRUE(check_path(g, MoveTable(g, DiagonalRule::always), s, t, test::serials({1, 2, 6, 9})));
  Path off = test::serials({1, 2, 3, 6, 9});
  off[2] = 99;
  EXPECT_NE(check_path(g, m, s, t, off).reason.find("off the map"), std::string::npos);
}

TEST(Path, EraseLoopsCutsTheSegmentBetweenVisits) {
  EXPECT_EQ(erase_loops(Path{1, 2, 3, 2, 4}), (Path{1, 2, 4}));
  EXPECT_EQ(erase_loops(Path{1, 2, 3, 4, 2, 5, 3, 6}), (Path{1, 2, 5, 3, 6}));
  EXPECT_EQ(erase_loops(Path{1, 2, 3, 1, 4}), (Path{1, 4}));
  EXPECT_EQ(erase_loops(Path{7, 7, 7}), (Path{7}));
  EXPECT_EQ(erase_loops(Path{}), (Path{}));
  EXPECT_EQ(erase_loops(Path{1, 2, 3}), (Path{1, 2, 3}));
}

// The definition itself, quadratically: from each kept cell jump past its last visit.
static Path erase_loops_by_definition(const Path& path) {
  Path out;
  for (std::size_t i = 0; i < path.size();) {
    out.push_back(path[i]);
    std::size_t last = i;
    for (std::size_t j = i; j < path.size(); ++j)
      if (path[j] == path[i]) last = j;
    i = last + 1;
  }
  return out;
}

TEST(Path, EraseLoopsMatchesItsDefinitionOnLongRandomWalks) {
  // Cells from small and large ranges: many repeats, and cells far apart (the table hashes them).
  Rng rng(7);
  for (int round = 0; round < 200; ++round) {
    const auto span = static_cast<std::uint64_t>(round % 2 ? 50 : 5'000'000);
    Path p(1 + rng.below(3000));
    for (Cell& c : p) c = static_cast<Cell>(rng.below(span));
    EXPECT_EQ(erase_loops(p), erase_loops_by_definition(p)) << "round " << round;
  }
}

// The step check without a move table says what the table says: on random maps under every rule,
// for random walks over the eight offsets and a jump now and then (legal and illegal steps mixed),
// the first illegal step is the first the table has no direction for, or a cell off the map.
TEST(Path, FirstIllegalStepIsTheMoveTablesUnderEveryRule) {
  std::mt19937_64 rng(41);
  int found = 0, open = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Grid g = test::random_grid(9, 7, 0.25, rng);
    for (DiagonalRule rule : all_diagonal_rules) {
      const MoveTable moves(g, rule);
      Path p{static_cast<Cell>(rng() % static_cast<std::uint64_t>(g.size()))};
      const int n = 1 + static_cast<int>(rng() % 12);
      for (int i = 0; i < n; ++i) {
        const int d = static_cast<int>(rng() % 8);
        const int x = g.x_of(p.back()) + direction_dx[d] * (rng() % 10 == 0 ? 2 : 1), y = g.y_of(p.back()) + direction_dy[d];
        p.push_back(g.contains(x, y) ? g.index(x, y) : Cell{-1});
        if (p.back() < 0) break;
      }
      std::ptrdiff_t expected = g.blocked(p[0]) ? 0 : -1;
      for (std::size_t i = 1; expected < 0 && i < p.size(); ++i)
        if (p[i] < 0 || moves.direction_between(p[i - 1], p[i]) < 0) expected = static_cast<std::ptrdiff_t>(i - 1);
      ASSERT_EQ(first_illegal_step(g, rule, p), expected) << "trial " << trial << ", rule " << to_string(rule);
      (expected < 0 ? open : found) += 1;
    }
  }
  EXPECT_GT(open, 50);  // both outcomes were tried
  EXPECT_GT(found, 50);
}

TEST(Problem, RefusesAStartOnAnObstacle) {
  const Grid g(10, 10);
  const Problem p(g, 0, 99, DiagonalRule::always);
  EXPECT_EQ(p.rule(), DiagonalRule::always);
  EXPECT_THROW(Problem(test::drawn({"#.", ".."}), 2, 1), InvalidArgument);  // start: index 2 = top-left
}

TEST(DistanceMatrix, IsCellDistanceOfEveryPairBitForBit) {
  for (const Grid& g : {Grid(1, 1), Grid(1, 9), Grid(9, 1), Grid(31, 23)}) {
    const Eigen::MatrixXd d = distance_matrix(g);
    ASSERT_EQ(d.rows(), g.size());
    ASSERT_EQ(d.cols(), g.size());
    for (Cell i = 0; i < g.size(); ++i)
      for (Cell j = 0; j < g.size(); ++j) ASSERT_EQ(d(i, j), cell_distance(g, i, j)) << g.width() << " " << i << " " << j;
  }
}

TEST(DistanceMatrix, MatchesDefinitionThreeAndRefusesLargeMaps) {
  const Grid g(10, 10);
  const Eigen::MatrixXd d = distance_matrix(g);
  EXPECT_EQ(d.rows(), 100);
  EXPECT_DOUBLE_EQ(d(0, 99), 9 * sqrt2);
  EXPECT_DOUBLE_EQ(d(0, 12), std::hypot(2.0, 1.0));
  EXPECT_TRUE(d.isApprox(d.transpose()));
  EXPECT_NO_THROW(distance_matrix(Grid(100, 100)));
  EXPECT_THROW(distance_matrix(Grid(101, 100)), InvalidArgument);
}
