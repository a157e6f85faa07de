// The cluster abstraction (abstraction.hpp), its queries (abstract_query.hpp), HPA*'s abstract
// search and the corridor phase (corridor = colony, hpa) on random seeded maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <tuple>
#include <utility>

#include "acoga/abstract_astar.hpp"
#include "acoga/abstract_query.hpp"
#include "acoga/abstraction.hpp"
#include "acoga/algorithms/corridor.hpp"
#include "acoga/astar.hpp"
#include "acoga/connectivity.hpp"
#include "acoga/ops/abstract_colony.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;
using test::random_grid;

namespace {

Grid mirrored(const Grid& g) {
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(g.size()));
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) cells[static_cast<std::size_t>(g.index(g.width() - 1 - x, y))] = g.blocked(g.index(x, y));
  return Grid(g.width(), g.height(), cells);
}
Cell mirror_cell(const Grid& g, Cell c) { return g.index(g.width() - 1 - g.x_of(c), g.y_of(c)); }

// The grid with every cell outside the box blocked: A* on it is a search confined to the box.
Grid confined(const Grid& g, const detail::Box& b) {
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(g.size()), 1);
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x) cells[static_cast<std::size_t>(g.index(x, y))] = g.blocked(g.index(x, y));
  return Grid(g.width(), g.height(), cells);
}

std::set<Cell> node_cells(const Abstraction& a) {
  std::set<Cell> s;
  for (std::int32_t n = 0; n < a.node_count(); ++n) s.insert(a.cell(n));
  return s;
}

// Union-find over the abstract graph's edges: a representative per node.
std::vector<std::int32_t> abstract_components(const Abstraction& a) {
  std::vector<std::int32_t> up(static_cast<std::size_t>(a.node_count()));
  std::iota(up.begin(), up.end(), 0);
  const auto root = [&](std::int32_t v) {
    while (up[static_cast<std::size_t>(v)] != v) v = up[static_cast<std::size_t>(v)] = up[static_cast<std::size_t>(up[static_cast<std::size_t>(v)])];
    return v;
  };
  for (std::int32_t u = 0; u < a.node_count(); ++u)
    for (std::size_t e = a.first_edge(u); e < a.last_edge(u); ++e) up[static_cast<std::size_t>(root(u))] = root(a.edge(e).to);
  for (std::int32_t u = 0; u < a.node_count(); ++u) up[static_cast<std::size_t>(u)] = root(u);
  return up;
}

double route_length(const AbstractQuery& q, const AbstractRoute& r) {
  double total = 0;
  for (std::size_t i = 1; i < r.size(); ++i) {
    double cost = -1;
    q.for_each_edge(r[i - 1], [&](std::int32_t to, double c, std::size_t) {
      if (to == r[i]) cost = c;
    });
    EXPECT_GE(cost, 0) << "no edge " << r[i - 1] << " -> " << r[i];
    total += cost;
  }
  return total;
}

// A start and a goal of g, free, connected under only_when_no_obstacle and at least `apart`
// (octile, no diagonals) apart, drawn uniformly.
std::pair<Cell, Cell> distant_pair(const Grid& g, double apart, std::mt19937_64& rng) {
  std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
  const auto labels = components(g, DiagonalRule::only_when_no_obstacle);
  Cell s = cell(rng), t = cell(rng);
  while (g.blocked(s) || g.blocked(t) || !labels->connected(s, t) || octile_distance(g, s, t, DiagonalRule::never) < apart)
    s = cell(rng), t = cell(rng);
  return {s, t};
}

Params corridor_params(Corridor mode, int ants, int iterations) {
  Params p = test::quick_params(ants, iterations, 1);
  p.corridor = mode;
  p.cluster = 8;
  p.corridor_iterations = 5;
  return p;
}

}  // namespace

TEST(Abstraction, EntrancesSitWhereHpaStarPutsThem) {
  // Two 6 x 6 clusters side by side; the border is between columns 5 and 6.
  const Grid open = test::drawn({"............", "............", "............",
                                 "............", "............", "............"});
  const Abstraction a(open, *move_table(open, DiagonalRule::only_when_no_obstacle), 6);
  // One run of 6 pairs: a pair at each end.
  EXPECT_EQ(node_cells(a), (std::set<Cell>{open.index(5, 0), open.index(6, 0), open.index(5, 5), open.index(6, 5)}));
  // A blocked cell splits the run into 2 pairs (both middle pairs of an even run) and 3 (its
  // middle). The file's row 3 from the top is y = 2 (y points up).
  const Grid split = test::drawn({"............", "............", "............",
                                  "......#.....", "............", "............"});
  ASSERT_TRUE(split.blocked(split.index(6, 2)));
  std::set<Cell> expected;
  for (int y : {0, 1, 4}) expected.insert(split.index(5, y)), expected.insert(split.index(6, y));
  EXPECT_EQ(node_cells(Abstraction(split, *move_table(split, DiagonalRule::only_when_no_obstacle), 6)), expected);
  // A wall with no gap: no entrance, no node.
  const Grid wall = test::drawn({"......#.....", "......#.....", "......#.....",
                                 "......#.....", "......#.....", "......#....."});
  EXPECT_EQ(Abstraction(wall, *move_table(wall, DiagonalRule::only_when_no_obstacle), 6).node_count(), 0);
}

TEST(Abstraction, ADiagonalPastTwoBlockedCornersIsAnEntranceUnderAlwaysOnly) {
  // Clusters of 2: the two free squares touch only where (1, 1) meets (2, 2), past two blocked cells.
  const Grid g = test::drawn({"##..", "##..", "..##", "..##"});
  for (DiagonalRule rule : all_diagonal_rules) {
    const Abstraction a(g, *move_table(g, rule), 2);
    if (rule != DiagonalRule::always) {
      EXPECT_EQ(a.node_count(), 0) << to_string(rule);
      continue;
    }
    ASSERT_EQ(node_cells(a), (std::set<Cell>{g.index(1, 1), g.index(2, 2)}));
    ASSERT_EQ(a.last_edge(0) - a.first_edge(0), 1u);
    EXPECT_DOUBLE_EQ(a.edge(a.first_edge(0)).cost, sqrt2);
  }
}

TEST(Abstraction, IntraClusterEdgesAreConfinedShortestPaths) {
  std::mt19937_64 rng(2404);
  for (DiagonalRule rule : all_diagonal_rules)
    for (int cluster : {5, 8, 16}) {
      const Grid g = random_grid(37, 29, 0.3, rng);
      const Abstraction a(g, *move_table(g, rule), cluster);
      ASSERT_GT(a.node_count(), 0);
      for (int k = 0; k < a.cluster_count(); ++k) {
        const Grid inside = confined(g, a.box(k));
        const auto moves = move_table(inside, rule);
        for (std::int32_t u = a.first_node(k); u < a.last_node(k); ++u) {
          std::map<std::int32_t, double> edges;
          for (std::size_t e = a.first_edge(u); e < a.last_edge(u); ++e)
            if (a.cluster_of(g, a.cell(a.edge(e).to)) == k) edges[a.edge(e).to] = a.edge(e).cost;
          for (std::int32_t v = a.first_node(k); v < a.last_node(k); ++v) {
            if (v == u) continue;
            const ShortestPath sp = shortest_path(inside, *moves, a.cell(u), a.cell(v));
            ASSERT_EQ(edges.count(v) == 1, sp.reachable()) << to_string(rule) << " cluster " << k;
            if (sp.reachable()) {
              EXPECT_NEAR(edges[v], sp.length, 1e-9);
            }
          }
        }
      }
    }
}

TEST(Abstraction, ConnectsWhatTheGridConnectsUnderEveryRule) {
  std::mt19937_64 rng(2424);
  for (DiagonalRule rule : all_diagonal_rules)
    for (double density : {0.2, 0.35, 0.45}) {
      const Grid g = random_grid(41, 35, density, rng);
      const auto labels = components(g, rule);
      const auto a = abstraction(g, rule, 8);
      const auto up = abstract_components(*a);
      for (std::int32_t u = 0; u < a->node_count(); ++u)
        for (std::int32_t v = u + 1; v < a->node_count(); ++v)
          ASSERT_EQ(up[static_cast<std::size_t>(u)] == up[static_cast<std::size_t>(v)], labels->connected(a->cell(u), a->cell(v)))
              << to_string(rule) << " density " << density;
      // A query's route exists exactly when the goal is reachable; its refinement is a valid path
      // no shorter than A*'s and no longer than the route.
      std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
      for (int i = 0; i < 60; ++i) {
        const Cell s = cell(rng), t = cell(rng);
        if (g.blocked(s) || g.blocked(t)) continue;
        const Problem problem(g, s, t, rule);
        const AbstractQuery q(problem, a);
        const auto route = abstract_astar(q);
        ASSERT_EQ(route.has_value(), labels->connected(s, t)) << to_string(rule) << " " << s << " -> " << t;
        if (!route) continue;
        Rng draw(static_cast<std::uint64_t>(i));
        const Path path = q.refine(*route, draw);
        ASSERT_TRUE(check_path(g, problem.moves(), s, t, path).valid) << check_path(g, problem.moves(), s, t, path).reason;
        const double length = path_length(g, path);
        EXPECT_GE(length, shortest_path(g, s, t, rule).length - 1e-9);
        EXPECT_LE(length, route_length(q, *route) + 1e-9);
      }
    }
}

TEST(Abstraction, IsBuiltOncePerGridRuleAndClusterSize) {
  std::mt19937_64 rng(7);
  const Grid g = random_grid(32, 32, 0.25, rng);
  const auto a = abstraction(g, DiagonalRule::never, 8);
  EXPECT_EQ(a, abstraction(g, DiagonalRule::never, 8));
  EXPECT_NE(a, abstraction(g, DiagonalRule::never, 16));
  EXPECT_NE(a, abstraction(g, DiagonalRule::always, 8));
  EXPECT_GT(a->bytes(), 0u);
  EXPECT_THROW(abstraction(g, DiagonalRule::never, 17), InvalidArgument);
}

TEST(Abstraction, AMirroredMapHasTheMirroredGraph) {
  // No orientation bias by construction: the clusters tile both maps alike (the width is a
  // multiple of the cluster size), the entrances of a run are symmetric about its middle, and the
  // edges' lengths are the mirrored searches'.
  std::mt19937_64 rng(99);
  for (DiagonalRule rule : all_diagonal_rules) {
    const Grid g = random_grid(48, 40, 0.3, rng), m = mirrored(g);
    const Abstraction a(g, *move_table(g, rule), 8), b(m, *move_table(m, rule), 8);
    std::set<std::tuple<Cell, Cell, long long>> ea, eb;
    for (std::int32_t u = 0; u < a.node_count(); ++u)
      for (std::size_t e = a.first_edge(u); e < a.last_edge(u); ++e)
        ea.insert({mirror_cell(g, a.cell(u)), mirror_cell(g, a.cell(a.edge(e).to)), std::llround(a.edge(e).cost * 1e9)});
    for (std::int32_t u = 0; u < b.node_count(); ++u)
      for (std::size_t e = b.first_edge(u); e < b.last_edge(u); ++e)
        eb.insert({b.cell(u), b.cell(b.edge(e).to), std::llround(b.edge(e).cost * 1e9)});
    EXPECT_EQ(ea, eb) << to_string(rule);
  }
}

TEST(Corridor, PathsAreValidNeverShorterThanAStarAndSeeded) {
  std::mt19937_64 rng(4242);
  for (DiagonalRule rule : all_diagonal_rules)
    for (int i = 0; i < 6; ++i) {
      const Grid g = random_grid(48, 40, 0.3, rng);
      std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
      Cell s = cell(rng), t = cell(rng);
      while (g.blocked(s) || g.blocked(t) || !components(g, rule)->connected(s, t) || s == t) s = cell(rng), t = cell(rng);
      const Problem problem(g, s, t, rule);
      const double optimum = shortest_path(g, s, t, rule).length;
      for (Algorithm alg : all_algorithms())
        for (auto [mode, routes] : std::initializer_list<std::pair<Corridor, int>>{{Corridor::colony, 1}, {Corridor::colony, 3}, {Corridor::hpa, 1}})
          for (std::uint64_t seed : {0u, 1u}) {
            Params p = corridor_params(mode, 3, 2);
            p.corridor_routes = routes;  // 3: the paths of several corridors refined, the shortest kept
            if (routes == 3) {  // and no fence, the routes scored on the abstract graph (the default: band 2, grid)
              p.corridor_band = 0;
              p.corridor_score = CorridorScore::abstract;
            }
            const RunResult r = plan(problem, alg, p, seed);
            ASSERT_TRUE(check_path(g, problem.moves(), s, t, r.path).valid) << to_string(rule) << " " << to_string(alg);
            EXPECT_GE(r.length, optimum - 1e-9);
            const RunResult again = plan(problem, alg, p, seed);
            EXPECT_EQ(again.path, r.path);
            EXPECT_EQ(again.history.best, r.history.best);
          }
    }
}

TEST(Corridor, TheAbstractColonysRouteDependsOnTheSeed) {
  std::mt19937_64 rng(31);
  const Grid g = random_grid(64, 64, 0.3, rng);
  const auto [s, t] = distant_pair(g, 60, rng);
  const Problem problem(g, s, t);
  const AbstractQuery q(problem, abstraction(g, problem.rule(), 8));
  ops::AbstractColonyConfig c;
  c.ants = 2, c.iterations = 2;
  const ops::PheromoneLevels levels = ops::resolve_levels(problem, {});
  std::set<AbstractRoute> routes;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    Rng draw(seed);
    const auto found = ops::AbstractColony(c)(q, levels, draw);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->route.front(), q.start_node());
    EXPECT_EQ(found->route.back(), q.goal_node());
    EXPECT_NEAR(found->length, route_length(q, found->route), 1e-9);
    Rng again(seed);
    EXPECT_EQ(ops::AbstractColony(c)(q, levels, again)->route, found->route);
    routes.insert(found->route);
  }
  EXPECT_GE(routes.size(), 2u);
}

// corridor_routes: the colony keeps the best route of each of up to k corridors, its best route
// first; keeping them draws nothing, so its best route and the engine's state after it are those
// of k = 1. Kept routes are valid routes of distinct corridors (each shares at most half the
// clusters of the one crossing fewer), none shorter than the first.
TEST(Corridor, TheColonyKeepsTheBestRouteOfEachOfKCorridors) {
  std::mt19937_64 rng(77);
  int several = 0;
  for (int i = 0; i < 6; ++i) {
    const Grid g = random_grid(96, 96, 0.25, rng);
    const auto [s, t] = distant_pair(g, 80, rng);
    const Problem problem(g, s, t);
    const AbstractQuery q(problem, abstraction(g, problem.rule(), 8));
    const ops::PheromoneLevels levels = ops::resolve_levels(problem, {});
    ops::AbstractColonyConfig one;
    one.ants = 6, one.iterations = 6, one.q0 = 0.5;  // exploring ants: routes through several corridors
    ops::AbstractColonyConfig many = one;
    many.routes = 4;
    Rng a(static_cast<std::uint64_t>(i)), b(static_cast<std::uint64_t>(i));
    const auto best = ops::AbstractColony(one)(q, levels, a);
    const auto kept = ops::AbstractColony(many)(q, levels, b);
    ASSERT_TRUE(best && kept);
    EXPECT_EQ(a(), b()) << "keeping routes drew from the engine";
    ASSERT_EQ(best->routes, std::vector<AbstractRoute>{best->route});
    EXPECT_EQ(kept->route, best->route);
    EXPECT_EQ(kept->steps, best->steps);
    ASSERT_FALSE(kept->routes.empty());
    ASSERT_LE(kept->routes.size(), 4u);
    EXPECT_EQ(kept->routes.front(), kept->route);
    std::vector<std::set<int>> clusters;
    for (const AbstractRoute& r : kept->routes) {
      EXPECT_EQ(r.front(), q.start_node());
      EXPECT_EQ(r.back(), q.goal_node());
      EXPECT_GE(route_length(q, r), kept->length - 1e-9);
      std::set<int> c;
      for (std::int32_t n : r) c.insert(q.graph().cluster_of(g, q.cell(n)));
      for (const std::set<int>& other : clusters) {
        std::size_t shared = 0;
        for (int k : c) shared += other.count(k);
        EXPECT_LE(2 * shared, std::min(c.size(), other.size())) << "two kept routes of one corridor";
      }
      clusters.push_back(c);
    }
    several += kept->routes.size() > 1;
  }
  EXPECT_GE(several, 3) << "the test needs queries with more than one corridor";
}

TEST(Corridor, AMirroredMapGivesTheSameGapsWithinATolerance) {
  // The mirrored map's abstraction is the mirror image (above) but its nodes are numbered in
  // another order, so seed by seed the runs differ; over seeds the gaps must agree.
  std::mt19937_64 rng(5150);
  const Grid g = random_grid(64, 48, 0.3, rng), m = mirrored(g);
  double gap_g = 0, gap_m = 0;
  int runs = 0;
  for (int query = 0; query < 6; ++query) {
    const auto [s, t] = distant_pair(g, 40, rng);
    const double optimum = shortest_path(g, s, t).length;
    const Problem pg(g, s, t), pm(m, mirror_cell(g, s), mirror_cell(g, t));
    Params p = corridor_params(Corridor::colony, 2, 1);
    p.relay = 0, p.taut = TautOn::off;  // the corridor's own choice, unrepaired
    for (std::uint64_t seed = 0; seed < 20; ++seed, ++runs) {
      gap_g += plan(pg, Algorithm::aca, p, seed).length / optimum - 1;
      gap_m += plan(pm, Algorithm::aca, p, seed).length / optimum - 1;
    }
  }
  gap_g /= runs, gap_m /= runs;
  EXPECT_GT(gap_g, 0.0);  // the comparison means something: the runs are not all optimal
  EXPECT_NEAR(gap_g, gap_m, 0.02 + 0.15 * gap_g) << "mean gap " << gap_g << " against mirrored " << gap_m;
}

TEST(Corridor, OffDrawsNothingAndChangesNothing) {
  std::mt19937_64 rng(77);
  const Grid g = random_grid(40, 40, 0.25, rng);
  Cell s = 0, t = g.size() - 1;
  while (g.blocked(s)) ++s;
  while (g.blocked(t)) --t;
  if (!components(g, DiagonalRule::only_when_no_obstacle)->connected(s, t)) GTEST_SKIP() << "drawn map disconnected";
  const Problem problem(g, s, t);
  Params off = test::quick_params(4, 3, 1);
  off.corridor = Corridor::off;
  Params other = off;
  other.cluster = 5, other.corridor_iterations = 2, other.corridor_stall = 1;
  other.corridor_handoff = CorridorHandoff::pheromone, other.corridor_band = 1, other.corridor_routes = 3;
  for (Algorithm alg : all_algorithms()) {
    const RunResult a = plan(problem, alg, off, 3), b = plan(problem, alg, other, 3);
    EXPECT_EQ(a.path, b.path) << to_string(alg);
    EXPECT_EQ(a.history.best, b.history.best) << to_string(alg);
    EXPECT_EQ(a.ant_steps, b.ant_steps) << to_string(alg);
  }
}

// Every planner is handed the corridor's path and never ends longer than it: with HPA*'s
// corridor (deterministic but for ties among equal refinements) each planner's mean gap over
// fixed seeds and queries is below half its mean gap without a corridor, on maps where the planners
// alone are not optimal. Quick runs (3 ants, 2 iterations, no relay) so that the planners' own
// search is weak, as on a large map.
TEST(Corridor, EveryPlannerStartsFromTheCorridorsPath) {
  std::mt19937_64 rng(9090);
  const Grid g = random_grid(80, 80, 0.3, rng);
  const auto labels = components(g, DiagonalRule::only_when_no_obstacle);
  std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
  std::vector<std::pair<Cell, Cell>> queries;
  while (queries.size() < 5) {
    const Cell s = cell(rng), t = cell(rng);
    if (!g.blocked(s) && !g.blocked(t) && labels->connected(s, t) && octile_distance(g, s, t, DiagonalRule::never) >= 60)
      queries.emplace_back(s, t);
  }
  for (Algorithm alg : all_algorithms()) {
    double with = 0, without = 0;
    for (const auto& [s, t] : queries) {
      const Problem problem(g, s, t);
      const double optimum = shortest_path(g, s, t).length;
      Params off = test::quick_params(3, 2, 1);
      off.relay = 0;
      Params hpa = off;
      hpa.corridor = Corridor::hpa, hpa.cluster = 8;
      for (std::uint64_t seed = 0; seed < 4; ++seed) {
        const RunResult a = plan(problem, alg, hpa, seed), b = plan(problem, alg, off, seed);
        ASSERT_TRUE(!a.path.empty() && !b.path.empty()) << to_string(alg);
        with += a.length / optimum - 1, without += b.length / optimum - 1;
      }
    }
    EXPECT_LT(with, 0.5 * without) << to_string(alg) << ": summed gap " << with << " with the corridor, " << without
                                   << " without";
  }
}

TEST(Corridor, TheSameSeedGivesTheSameRunOnAnyThreadCount) {
  // The abstraction is built by whichever thread asks first; a copy of the grid builds its own.
  std::mt19937_64 rng(808);
  const Grid g = random_grid(64, 64, 0.3, rng), copy = g;
  std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
  Cell s = cell(rng), t = cell(rng);
  while (g.blocked(s) || g.blocked(t) || !components(g, DiagonalRule::only_when_no_obstacle)->connected(s, t) ||
         octile_distance(g, s, t, DiagonalRule::never) < 50)
    s = cell(rng), t = cell(rng);
  const Params p = corridor_params(Corridor::colony, 4, 3);
  for (Algorithm alg : all_algorithms()) {
    const auto together = plan_many(Problem(g, s, t), alg, p, test::seeds(6), 2);
    const Problem alone(copy, s, t);
    for (std::size_t i = 0; i < together.size(); ++i) {
      const RunResult r = plan(alone, alg, p, i);
      EXPECT_EQ(together[i].result.path, r.path) << to_string(alg) << " seed " << i;
      EXPECT_EQ(together[i].result.ant_steps, r.ant_steps) << to_string(alg) << " seed " << i;
    }
  }
}

// A spent time_limit ends the abstract colony after its first iteration, whatever
// corridor_iterations asks: the run ends with a path and says why it stopped. (The limit is
// spent before the run starts, so nothing here depends on how fast the machine is.)
TEST(Corridor, ASpentTimeLimitEndsTheAbstractColony) {
  std::mt19937_64 rng(2024);
  const Grid g = random_grid(64, 64, 0.3, rng);
  std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
  Cell s = cell(rng), t = cell(rng);
  while (g.blocked(s) || g.blocked(t) || !components(g, DiagonalRule::only_when_no_obstacle)->connected(s, t) ||
         octile_distance(g, s, t, DiagonalRule::never) < 40)
    s = cell(rng), t = cell(rng);
  const Problem problem(g, s, t);
  Params p = corridor_params(Corridor::colony, 4, 1000);
  p.corridor_iterations = 10000000, p.corridor_stall = 0, p.time_limit = 1e-9;
  for (Algorithm alg : all_algorithms()) {
    const RunResult r = plan(problem, alg, p, 1);
    ASSERT_TRUE(check_path(g, problem.moves(), s, t, r.path).valid) << to_string(alg);
    EXPECT_EQ(r.stopped_by, StopReason::time_limit) << to_string(alg);
    EXPECT_LT(r.ant_steps, 4LL * 1000 * g.size()) << to_string(alg);  // far fewer than 10^7 iterations' worth
  }
}

// corridor_band = b fences every cell but those of the clusters within b - 1 clusters (across,
// down or diagonally) of one the paths cross; the paths' own cells are never fenced. And a
// planner run with a band still returns a valid path, never shorter than A*'s.
TEST(Corridor, TheBandFencesAllButTheClustersNearThePaths) {
  std::mt19937_64 rng(909);
  const Grid g = random_grid(70, 45, 0.25, rng);  // clusters of 8: part ones at both ends
  const auto [s, t] = distant_pair(g, 50, rng);
  const Problem problem(g, s, t);
  const auto graph = abstraction(g, problem.rule(), 8);
  const std::vector<Path> paths{shortest_path(g, s, t, problem.rule()).path};
  const int across = graph->across();
  std::set<int> crossed;
  for (Cell c : paths[0]) crossed.insert(graph->cluster_of(g, c));
  for (int band : {1, 2, 3}) {
    const ops::VisitedSet fence = algorithms::corridor_fence(problem, *graph, paths, band);
    for (Cell c = 0; c < g.size(); ++c) {
      const int k = graph->cluster_of(g, c);
      bool near = false;
      for (int q : crossed)
        near = near || (std::abs(q % across - k % across) < band && std::abs(q / across - k / across) < band);
      ASSERT_EQ(fence.contains(c), !near) << "band " << band << " cell " << c;
    }
    for (Cell c : paths[0]) EXPECT_FALSE(fence.contains(c));
    Params p = corridor_params(Corridor::colony, 4, 3);
    p.corridor_band = band;
    for (Algorithm alg : {Algorithm::aca, Algorithm::aca_ga}) {
      const RunResult r = plan(problem, alg, p, 5);
      ASSERT_TRUE(check_path(g, problem.moves(), s, t, r.path).valid) << to_string(alg);
      EXPECT_GE(r.length, shortest_path(g, s, t, problem.rule()).length - 1e-9);
    }
  }
}
