#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "acoga/astar.hpp"
#include "acoga/io/movingai.hpp"
#include "acoga/ops/colony_population.hpp"
#include "acoga/ops/crossover.hpp"
#include "acoga/ops/fitness.hpp"
#include "acoga/ops/mutation.hpp"
#include "acoga/ops/population.hpp"
#include "acoga/ops/repair.hpp"
#include "acoga/ops/selection.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
const Grid open10(10, 10);
}  // namespace

TEST(Fitness, ThesisFormula) {
  // f = 1 / ((1 + 1 / sqrt(N - 1)) d)
  EXPECT_DOUBLE_EQ(ops::fitness(13.8995, 12), 1.0 / ((1 + 1 / std::sqrt(11.0)) * 13.8995));
  EXPECT_GT(ops::fitness(10, 5), ops::fitness(11, 5));
  EXPECT_TRUE(std::isinf(ops::fitness(0, 1)));
}

TEST(Selection, RouletteFollowsTheThesisExample) {
  // Fitness 2, 3, 5: drawn with probabilities 0.2, 0.3, 0.5.
  const ops::RouletteWheel wheel({2, 3, 5});
  Rng rng(9);
  int counts[3] = {0, 0, 0};
  const int n = 30000;
  for (int i = 0; i < n; ++i) ++counts[wheel.spin(rng)];
  EXPECT_NEAR(counts[0] / double(n), 0.2, 0.01);
  EXPECT_NEAR(counts[1] / double(n), 0.3, 0.01);
  EXPECT_NEAR(counts[2] / double(n), 0.5, 0.01);
  EXPECT_EQ(ops::fittest({2, 5, 3, 5}, 2), (std::vector<std::size_t>{1, 3}));
}

TEST(Crossover, ThesisExampleAtSixtySix) {
  const Path a = test::serials({1, 4, 14, 25, 45, 56, 66, 99, 100});
  const Path b = test::serials({1, 4, 14, 15, 65, 66, 76, 80, 100});
  const auto shared = ops::shared_cells(a, b);
  ASSERT_EQ(shared.size(), 3u);  // 4, 14 and 66; never the start or the goal
  const auto at66 = shared[2];
  EXPECT_EQ(at66.cell, 65);
  const auto [c1, c2] = ops::cross_at(a, b, at66);
  EXPECT_EQ(c1, test::serials({1, 4, 14, 25, 45, 56, 66, 76, 80, 100}));
  EXPECT_EQ(c2, test::serials({1, 4, 14, 15, 65, 66, 99, 100}));
}

TEST(Crossover, SharedCellsMatchTheirDefinitionOnLongRandomPaths) {
  // Every interior cell of a that b's interior also holds, in a's order, with b's first visit.
  Rng rng(11);
  for (int round = 0; round < 100; ++round) {
    const auto span = static_cast<std::uint64_t>(round % 2 ? 40 : 3'000'000);
    Path a(2 + rng.below(2000)), b(2 + rng.below(2000));
    for (Cell& c : a) c = static_cast<Cell>(rng.below(span));
    for (Cell& c : b) c = static_cast<Cell>(rng.below(span));
    std::vector<std::tuple<Cell, std::size_t, std::size_t>> expected, got;
    for (std::size_t i = 1; i + 1 < a.size(); ++i)
      for (std::size_t j = 1; j + 1 < b.size(); ++j)
        if (a[i] == b[j]) {
          expected.emplace_back(a[i], i, j);
          break;
        }
    for (const auto& s : ops::shared_cells(a, b)) got.emplace_back(s.cell, s.in_a, s.in_b);
    EXPECT_EQ(got, expected) << "round " << round;
  }
}

TEST(Crossover, AcaGaExampleInThesisSection432) {
  const Path best = test::serials({1, 2, 3, 14, 25, 35, 45, 55, 65, 66, 77, 88, 99, 100});
  const Path other = test::serials({1, 2, 3, 4, 14, 25, 35, 45, 56, 66, 77, 88, 99, 100});
  EXPECT_NEAR(path_length(open10, best), 15.0711, 1e-4);
  EXPECT_NEAR(path_length(open10, other), 15.0711, 1e-4);
  const auto shared = ops::shared_cells(best, other);
  const auto at45 = *std::find_if(shared.begin(), shared.end(), [](const auto& s) { return s.cell == 44; });
  const auto [c1, c2] = ops::cross_at(best, other, at45);
  EXPECT_EQ(c1, test::serials({1, 2, 3, 14, 25, 35, 45, 56, 66, 77, 88, 99, 100}));
  EXPECT_EQ(c2, test::serials({1, 2, 3, 4, 14, 25, 35, 45, 55, 65, 66, 77, 88, 99, 100}));
  EXPECT_NEAR(path_length(open10, c1), 14.4853, 1e-4);
  EXPECT_NEAR(path_length(open10, c2), 15.6569, 1e-4);
}

TEST(Crossover, NoSharedInteriorCellMeansNoCrossoverAndChildrenLoseLoops) {
  Rng rng(1);
  const ops::SinglePointCrossover cross;
  EXPECT_FALSE(cross(test::serials({1, 2, 3, 10}), test::serials({1, 5, 6, 10}), rng));
  // Parents crossing twice: the children would revisit a cell; deletion removes the loop.
  const Path a = test::serials({1, 2, 3, 4, 5});
  const Path b = test::serials({1, 4, 7, 3, 5});
  for (int i = 0; i < 20; ++i) {
    auto kids = cross(a, b, rng);
    ASSERT_TRUE(kids);
    for (const Path* k : {&kids->first, &kids->second}) {
      EXPECT_EQ(erase_loops(*k), *k);
      EXPECT_EQ(k->front(), 0);
      EXPECT_EQ(k->back(), 4);
    }
  }
}

TEST(Crossover, ChildrenEqualCrossingThenLoopErasureForParentsWithNoCellTwice) {
  // The crossover skips loop erasure where the shared cells show there is no loop: against the
  // definition (cross_at, then erase_loops), the same draw, on parents that share many cells in
  // every order (cells drawn from a small span, each at most once a path).
  Rng rng(23);
  int erased = 0, kept = 0;
  const ops::SinglePointCrossover cross;
  for (int round = 0; round < 400; ++round) {
    const int span = 8 + static_cast<int>(rng.below(200));
    const auto draw = [&] {
      std::vector<Cell> interior;
      for (Cell c = 1; c + 1 < span; ++c)
        if (rng.chance(0.5)) interior.push_back(c);
      for (std::size_t i = interior.size(); i > 1; --i) std::swap(interior[i - 1], interior[rng.below(i)]);
      // Runs of a path in a corridor: sort some stretches, so that parents also share order.
      if (rng.chance(0.5)) std::sort(interior.begin(), interior.begin() + static_cast<std::ptrdiff_t>(interior.size() / 2));
      Path p{0};
      p.insert(p.end(), interior.begin(), interior.end());
      p.push_back(span - 1);
      return p;
    };
    const Path a = draw(), b = draw();
    Rng mine = rng, theirs = rng;
    const auto got = cross(a, b, mine);
    const auto shared = ops::shared_cells(a, b);
    if (shared.empty()) {
      EXPECT_FALSE(got);
      continue;
    }
    auto want = ops::cross_at(a, b, shared[static_cast<std::size_t>(theirs.below(shared.size()))]);
    erased += erase_loops(want.first) != want.first;
    kept += erase_loops(want.first) == want.first;
    want = {erase_loops(want.first), erase_loops(want.second)};
    ASSERT_TRUE(got);
    EXPECT_EQ(got->first, want.first) << "round " << round;
    EXPECT_EQ(got->second, want.second) << "round " << round;
    rng = mine;
  }
  EXPECT_GT(erased, 50);  // both cases are exercised
  EXPECT_GT(kept, 50);
}

TEST(Mutation, ThesisExampleReplacesOneCell) {
  const Path p = test::serials({1, 4, 14, 25, 45, 56, 66, 99, 100});
  EXPECT_EQ(ops::replace_cell(p, 5, 54), test::serials({1, 4, 14, 25, 45, 55, 66, 99, 100}));
}

TEST(Mutation, MutantsAreValidPathsOrNothing) {
  const Grid g = test::drawn({"..........", "..##......", "..#....##.", ".......#..", "....##....",
                              "...###....", "..........", ".#.....##.", ".#......#.", ".........."});
  const Problem problem(g, 0, 99, DiagonalRule::only_when_no_obstacle);
  const auto optimum = shortest_path(g, problem.moves(), 0, 99);
  Rng rng(5);
  const ops::Mutation mutate;
  int changed = 0;
  for (int i = 0; i < 200; ++i) {
    auto m = mutate(problem, optimum.path, rng);
    if (!m) continue;
    EXPECT_TRUE(check_path(g, problem.moves(), 0, 99, *m)) << check_path(g, problem.moves(), 0, 99, *m).reason;
    changed += *m != optimum.path;
  }
  EXPECT_GT(changed, 50);
}

TEST(Mutation, ReconnectingAtTheCellReplacedIsReconnectingTheWholePath) {
  // reconnect_replaced against its definition, on loop-free random walks and every replacement
  // next to each of their interior cells: the same path or the same failure, and the generator
  // left in the same state.
  const Grid g = test::drawn({"..........", "..##......", "..#....##.", ".......#..", "....##....",
                              "...###....", "..........", ".#.....##.", ".#......#.", ".........."});
  int fallbacks = 0, total = 0;
  for (DiagonalRule rule : all_diagonal_rules) {
    const Problem problem(g, 0, 99, rule);
    Rng walks(9);
    const ops::Insertion insert;
    for (Path p : ops::initial_population(problem, 30, walks)) {
      ASSERT_EQ(erase_loops(p), p);
      for (std::size_t i = 1; i + 1 < p.size(); ++i)
        for (int d = 0; d < 8; ++d) {
          const int x = g.x_of(p[i]) + direction_dx[static_cast<std::size_t>(d)];
          const int y = g.y_of(p[i]) + direction_dy[static_cast<std::size_t>(d)];
          if (g.blocked_at(x, y)) continue;
          const Cell c = g.index(x, y);
          Rng a(1000 + i), b(1000 + i);
          const auto local = ops::reconnect_replaced(problem, p, i, c, insert, a);
          const auto whole = ops::reconnect(problem, ops::replace_cell(p, i, c), insert, b);
          ASSERT_EQ(local, whole) << to_string(rule) << " cell " << i << " -> " << c;
          ASSERT_EQ(a(), b()) << "the same draws";
          fallbacks += std::find(p.begin(), p.end(), c) != p.end();
          ++total;
        }
    }
  }
  EXPECT_GT(fallbacks, 100) << "replacements already on the path, the route through deletion";
  EXPECT_GT(total - fallbacks, 1000) << "replacements off the path, the route that copies once";
}

TEST(Deletion, RemovesObstacleCellsAndLoops) {
  const Grid g = test::drawn({"...", ".#.", "..."});
  // 5 is the obstacle; 2 comes back after 3.
  EXPECT_EQ(ops::deletion(g, test::serials({1, 2, 5, 3, 2, 6, 9})), test::serials({1, 2, 6, 9}));
}

TEST(Insertion, ReconnectsWithLegalMovesOrReportsFailure) {
  const Grid g = test::drawn({".....", ".###.", ".#...", ".#.#.", "....."});
  const Problem problem(g, 0, 24, DiagonalRule::only_when_no_obstacle);
  Rng rng(3);
  const ops::Insertion insert;
  for (int i = 0; i < 50; ++i) {
    const auto bridge = insert(problem, 0, 4, rng);  // along the bottom row
    ASSERT_TRUE(bridge);
    Path full{0};
    full.insert(full.end(), bridge->begin(), bridge->end());
    full.push_back(4);
    EXPECT_TRUE(check_path(g, problem.moves(), 0, 4, full)) << check_path(g, problem.moves(), 0, 4, full).reason;
  }
  // A cell walled in on every side cannot be reached: failure, not an invalid path.
  const Grid walled = test::drawn({"...", ".#.", "#.#", ".#."});
  const Problem w(walled, walled.index(0, 3), walled.index(1, 1), DiagonalRule::only_when_no_obstacle);
  EXPECT_FALSE(insert(w, w.start(), w.goal(), rng));
  const auto fixed = ops::reconnect(problem, test::serials({1, 3, 5, 25}), insert, rng);
  ASSERT_TRUE(fixed);
  EXPECT_TRUE(check_path(g, problem.moves(), 0, 24, *fixed));
}

TEST(Population, RandomWalksAreValidAndUnreachableGivesNone) {
  const Grid g = test::drawn({"......", ".####.", ".#..#.", ".#..#.", ".#....", "......"});
  const Problem problem(g, 0, g.index(3, 3), DiagonalRule::only_when_no_obstacle);
  Rng rng(11);
  const auto pop = ops::initial_population(problem, 30, rng);
  ASSERT_EQ(pop.size(), 30u);
  for (const Path& p : pop) EXPECT_TRUE(check_path(g, problem.moves(), problem.start(), problem.goal(), p));
  const Grid cut = test::drawn({"..#..", "..#..", "..#.."});
  const Problem none(cut, 0, 4, DiagonalRule::always);
  EXPECT_TRUE(ops::initial_population(none, 5, rng).empty());
}

// ga_init = colony: the population is the ants' walks, valid, simple and as many as asked on a
// large map; an unreachable goal still gives none.
TEST(Population, AColonysWalksAreValidAndUnreachableGivesNone) {
  const Grid g = io::read_map(test::repo_path("maps/benchmarks/movingai/maze512-32-9.map"));
  const auto scen = io::read_scenarios(test::repo_path("maps/benchmarks/movingai/maze512-32-9.map.scen"));
  const Problem problem(g, scen[2000].start_cell(g), scen[2000].goal_cell(g), DiagonalRule::only_when_no_obstacle);
  Rng rng(12);
  long long steps = 0;
  const Params p;  // the defaults: beta 5, dead_end share
  const auto pop = ops::ColonyPopulation{}(problem, ops::ColonyWalkConfig::of(p), 20, rng, steps);
  ASSERT_EQ(pop.size(), 20u);
  EXPECT_GT(steps, 0);
  for (const Path& q : pop) {
    EXPECT_TRUE(check_path(g, problem.moves(), problem.start(), problem.goal(), q));
    EXPECT_EQ(erase_loops(q).size(), q.size()) << "an ant never enters a cell twice";
  }
  const Grid cut = test::drawn({"..#..", "..#..", "..#.."});
  const Problem none(cut, 0, 4, DiagonalRule::always);
  EXPECT_TRUE(ops::ColonyPopulation{}(none, ops::ColonyWalkConfig::of(p), 5, rng, steps).empty());
}
