#include <gtest/gtest.h>

#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "acoga/astar.hpp"
#include "acoga/ops/relay.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
// A zigzag along a 40 x 2 strip: every move diagonal, so no leg is as short as its octile distance.
Path zigzag(const Grid& g) {
  Path p;
  for (int x = 0; x < g.width(); ++x) p.push_back(g.index(x, x % 2));
  return p;
}

struct Leg {
  Cell start, goal;
  std::size_t moves;
  bool operator==(const Leg& o) const { return start == o.start && goal == o.goal && moves == o.moves; }
};
}  // namespace

TEST(Relay, HandsOutLegsOverlappingByHalfAndNeverTheWholeQuery) {
  const Grid g(40, 2);
  const Path path = zigzag(g);
  const Problem problem(g, path.front(), path.back(), DiagonalRule::always);
  std::vector<Leg> legs;
  Path p = path;
  EXPECT_FALSE(ops::Relay{8}(problem, p, [&](const Problem& leg, std::size_t moves) -> std::optional<Path> {
    EXPECT_EQ(&leg.grid(), &g);
    EXPECT_EQ(&leg.moves(), &problem.moves()) << "a leg shares its query's move table";
    legs.push_back({leg.start(), leg.goal(), moves});
    return std::nullopt;
  }));
  EXPECT_EQ(p, path);
  std::vector<Leg> expected;
  for (std::size_t i = 0; i <= 32; i += 4) expected.push_back({path[i], path[std::min<std::size_t>(i + 8, 39)], std::min<std::size_t>(i + 8, 39) - i});
  EXPECT_EQ(legs, expected);

  legs.clear();
  EXPECT_FALSE(ops::Relay{39}(problem, p, [&](const Problem&, std::size_t) -> std::optional<Path> {
    ADD_FAILURE() << "a leg as long as the path is the query itself";
    return std::nullopt;
  }));
  EXPECT_FALSE(ops::Relay{0}(problem, p, [&](const Problem&, std::size_t) -> std::optional<Path> {
    ADD_FAILURE() << "span 0 is off";
    return std::nullopt;
  }));
}

TEST(Relay, SplicesInShorterLegsOnlyAndKeepsThePathValid) {
  const Grid g(40, 2);
  const Path path = zigzag(g);
  const Problem problem(g, path.front(), path.back(), DiagonalRule::always);
  // A leg planned again as long as it was (here: the very same cells) is left alone.
  Path same = path;
  EXPECT_FALSE(ops::Relay{8}(problem, same, [&](const Problem& leg, std::size_t) -> std::optional<Path> {
    const auto a = std::find(path.begin(), path.end(), leg.start()), b = std::find(path.begin(), path.end(), leg.goal());
    return Path(a, b + 1);
  }));
  EXPECT_EQ(same, path);
  // Shortest legs make every leg straight: the path ends valid, strictly shorter, from and to the same cells.
  Path p = path;
  EXPECT_TRUE(ops::Relay{8}(problem, p, [&](const Problem& leg, std::size_t) -> std::optional<Path> {
    return shortest_path(g, leg.moves(), leg.start(), leg.goal()).path;
  }));
  EXPECT_TRUE(check_path(g, problem.moves(), path.front(), path.back(), p));
  EXPECT_LT(path_length(g, p), path_length(g, path) - 1);
  EXPECT_GE(path_length(g, p), octile_distance(g, path.front(), path.back(), problem.rule()) - 1e-9);
}

TEST(Relay, ALegThatMeetsThePathElsewhereLeavesNoLoop) {
  // A U on an open map: up column 0, east along row 5, down column 5, 15 moves. The leg from
  // (0, 4) to (5, 3) comes back a shorter way that ends by climbing through (5, 2), a cell the
  // path reaches after the leg: the loop that leaves is cut out.
  const Grid g(10, 10);
  Path path;
  for (int y = 0; y <= 5; ++y) path.push_back(g.index(0, y));
  for (int x = 1; x <= 5; ++x) path.push_back(g.index(x, 5));
  for (int y = 4; y >= 0; --y) path.push_back(g.index(5, y));
  const Problem problem(g, path.front(), path.back(), DiagonalRule::always);
  const Path way{g.index(0, 4), g.index(1, 3), g.index(2, 2), g.index(3, 1), g.index(4, 1), g.index(5, 2), g.index(5, 3)};
  Path p = path;
  int asked = 0;
  EXPECT_TRUE(ops::Relay{8}(problem, p, [&](const Problem& leg, std::size_t) -> std::optional<Path> {
    if (leg.start() != way.front() || leg.goal() != way.back()) return std::nullopt;
    ++asked;
    return way;
  }));
  EXPECT_EQ(asked, 1);
  EXPECT_TRUE(check_path(g, problem.moves(), path.front(), path.back(), p));
  EXPECT_EQ(std::set<Cell>(p.begin(), p.end()).size(), p.size()) << "no cell twice";
  const Path expected{g.index(0, 0), g.index(0, 1), g.index(0, 2), g.index(0, 3), g.index(0, 4), g.index(1, 3),
                      g.index(2, 2), g.index(3, 1), g.index(4, 1), g.index(5, 2), g.index(5, 1), g.index(5, 0)};
  EXPECT_EQ(p, expected);
}

namespace {
// 48 x 48 cells, 38 % blocked at random, free corners: a maze of single cells with a long query.
Grid maze() {
  Rng maker(7);
  Grid g(48, 48);
  for (Cell c = 0; c < g.size(); ++c)
    if (maker.uniform() < 0.38) g.set_blocked(c, true);
  g.set_blocked(g.index(1, 1), false);
  g.set_blocked(g.index(46, 46), false);
  return g;
}
}  // namespace

TEST(Relay, ThePlannersRelayTheirBestPathOnAMazeOfSingleCells) {
  const Grid g = maze();  // legs of 16 moves
  const Cell start = g.index(1, 1), goal = g.index(46, 46);
  const Problem problem(g, start, goal, DiagonalRule::only_when_no_obstacle);
  const double optimum = shortest_path(g, problem.moves(), start, goal).length;
  ASSERT_TRUE(std::isfinite(optimum));
  for (Algorithm algorithm : {Algorithm::aca, Algorithm::aca_ga, Algorithm::ga_aca, Algorithm::ga}) {
    Params p;
    p.relay = 16;
    p.corridor = Corridor::off;  // what is relayed is the planners' own best path
    Params off = p;
    off.relay = 0;
    const RunResult a = plan(problem, algorithm, p, 3), b = plan(problem, algorithm, p, 3), c = plan(problem, algorithm, off, 3);
    ASSERT_EQ(a.status, Status::solved) << to_string(algorithm);
    EXPECT_TRUE(check_path(g, problem.moves(), start, goal, a.path)) << to_string(algorithm);
    EXPECT_GE(a.length, optimum - 1e-9) << to_string(algorithm);
    EXPECT_EQ(a.path, b.path) << to_string(algorithm) << ": the same seed, the same run";
    EXPECT_EQ(a.history.best, b.history.best) << to_string(algorithm);
    EXPECT_EQ(a.ant_steps, b.ant_steps) << to_string(algorithm);
    // GA-ACA's colony relays a path only when it beats the GA's best, which here it may not; its
    // GA phase, a seeding phase, relays nothing. The GA relays its new best individuals.
    if (algorithm != Algorithm::ga_aca) {
      EXPECT_GT(a.ant_steps, c.ant_steps) << to_string(algorithm) << ": the legs' ant steps are the run's";
    }
    if (algorithm == Algorithm::ga) { EXPECT_LT(a.length, c.length) << "relay shortened the GA's path here"; }
  }
}

TEST(Relay, APassThatGainsEnoughIsFollowedByOneWithItsLegsShifted) {
  const Grid g(40, 2);
  const Path path = zigzag(g);
  const Problem problem(g, path.front(), path.back(), DiagonalRule::always);
  // The first leg made straight: 8 moves for 8 sqrt 2, 6 % of the path; nothing else changes.
  Path p = path;
  std::vector<Cell> starts;
  const ops::Relay relay{8, 3};
  EXPECT_TRUE(relay(problem, p, [&](const Problem& leg, std::size_t) -> std::optional<Path> {
    starts.push_back(leg.start());
    if (starts.size() > 1) return std::nullopt;
    return shortest_path(g, leg.moves(), leg.start(), leg.goal()).path;
  }));
  ASSERT_TRUE(check_path(g, problem.moves(), path.front(), path.back(), p));
  // Pass one: legs from path cells 0, 4, ..., 32 (9 legs); pass two from 2, 6, ... of the new
  // path, which changes nothing and so is the last.
  ASSERT_EQ(starts.size(), 9u + 9u);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(starts[k], path[4 * k]);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(starts[9 + k], p[2 + 4 * k]);

  // A gain under min_gain ends the passes: the same one leg made straight on a path of 399 moves.
  const Grid wide(400, 2);
  const Path long_path = zigzag(wide);
  const Problem long_problem(wide, long_path.front(), long_path.back(), DiagonalRule::always);
  p = long_path;
  int asked = 0;
  EXPECT_TRUE((ops::Relay{8, 3})(long_problem, p, [&](const Problem& leg, std::size_t) -> std::optional<Path> {
    if (asked++ > 0) return std::nullopt;
    return shortest_path(wide, leg.moves(), leg.start(), leg.goal()).path;
  }));
  EXPECT_LT(path_length(wide, long_path) - path_length(wide, p), ops::Relay::min_gain * path_length(wide, long_path));
  EXPECT_EQ(asked, 99) << "legs from cells 0, 4, ..., 392: one pass";
}

TEST(Relay, TheLegsColoniesKeepToTheRunsTimeLimit) {
  // Legs that would run ten million iterations each (relay_stall = 0): only the run's time limit,
  // which each leg's colony is given what is left of, can stop them.
  const Grid g = maze();
  const Cell start = g.index(1, 1), goal = g.index(46, 46);
  const Problem problem(g, start, goal, DiagonalRule::only_when_no_obstacle);
  Params p;
  p.relay = 16;
  p.relay_stall = 0;
  p.iterations = 10000000;
  p.time_limit = 0.05;
  for (Algorithm a : {Algorithm::aca, Algorithm::aca_ga}) {
    const RunResult r = plan(problem, a, p, 1);
    EXPECT_EQ(r.status, Status::solved) << to_string(a);
    EXPECT_EQ(r.stopped_by, StopReason::time_limit) << to_string(a);
    EXPECT_LT(r.seconds, 30.0) << to_string(a);  // a bound, not a timing: the legs did stop
  }
}
