// D* Lite against A* from scratch: after every step of random change sequences on random maps,
// under every diagonal rule, the same lengths and valid paths; and what it is for, a replan
// after a change near the robot costs fewer expansions than a search from scratch.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "acoga/astar.hpp"
#include "acoga/dstar_lite.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {

Cell random_free(const Grid& g, std::mt19937_64& rng) {
  std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
  for (int tries = 0; tries < 10000; ++tries)
    if (const Cell c = cell(rng); g.free(c)) return c;
  return -1;
}

// The replan's answer against A* from scratch on `truth`, the map as it now is.
void expect_exact(const RunResult& r, const Grid& truth, DiagonalRule rule, Cell start, Cell goal, const std::string& where) {
  const bool reachable = truth.free(goal) && shortest_path(truth, start, goal, rule).reachable();
  ASSERT_EQ(r.status, reachable ? Status::solved : Status::unreachable) << where;
  if (!reachable) return;
  const ShortestPath a = shortest_path(truth, start, goal, rule);
  ASSERT_NEAR(r.length, a.length, 1e-9) << where;
  const PathCheck check = check_path(truth, MoveTable(truth, rule), start, goal, r.path);
  ASSERT_TRUE(check) << where << ": " << check.reason;
  ASSERT_EQ(r.length, path_length(truth, r.path)) << where;
}

}  // namespace

TEST(DStarLite, EqualsAStarFromScratchAfterEveryChangeOfRandomSequences) {
  int replans = 0, unreachable = 0;
  for (DiagonalRule rule : all_diagonal_rules) {
    for (int seq = 0; seq < 600; ++seq) {
      std::mt19937_64 rng(1000003ull * static_cast<unsigned>(rule) + static_cast<unsigned>(seq));
      const int w = std::uniform_int_distribution<int>(5, 24)(rng), h = std::uniform_int_distribution<int>(5, 24)(rng);
      Grid truth = test::random_grid(w, h, std::uniform_real_distribution<double>(0.05, 0.4)(rng), rng);
      Cell start = random_free(truth, rng), goal = random_free(truth, rng);
      if (start < 0 || goal < 0) continue;
      DStarLite d(truth, rule);
      const std::string at = "rule " + std::string(to_string(rule)) + ", sequence " + std::to_string(seq);
      RunResult r = d.plan(start, goal);
      expect_exact(r, truth, rule, start, goal, at + ", plan");
      for (int step = 0; step < 6; ++step) {
        // Cells toggled anywhere but under the robot, the goal among them now and then.
        std::vector<Cell> blocked, freed;
        const int k = std::uniform_int_distribution<int>(1, 8)(rng);
        std::uniform_int_distribution<Cell> cell(0, truth.size() - 1);
        for (int i = 0; i < k; ++i) {
          const Cell c = i == 0 && step == 3 ? goal : cell(rng);
          if (c == start || std::count(blocked.begin(), blocked.end(), c) || std::count(freed.begin(), freed.end(), c)) continue;
          (truth.blocked(c) ? freed : blocked).push_back(c);
        }
        for (Cell c : blocked) truth.set_blocked(c, true);
        for (Cell c : freed) truth.set_blocked(c, false);
        d.update(blocked, freed);
        ASSERT_EQ(d.grid(), truth);
        // The robot drives a few cells along its plan, or is carried elsewhere.
        if (r.status == Status::solved && std::bernoulli_distribution(0.6)(rng)) {
          const std::size_t ahead = std::min<std::size_t>(r.path.size() - 1, std::uniform_int_distribution<std::size_t>(0, 3)(rng));
          for (std::size_t i = 1; i <= ahead && truth.free(r.path[i]); ++i) start = r.path[i];
        } else if (const Cell c = random_free(truth, rng); c >= 0) {
          start = c;
        }
        r = d.replan(start);
        expect_exact(r, truth, rule, start, goal, at + ", step " + std::to_string(step));
        ++replans;
        unreachable += r.status == Status::unreachable;
      }
    }
  }
  // The sequences reach both answers often (what the comparison is worth).
  EXPECT_GT(replans, 10000);
  EXPECT_GT(unreachable, replans / 50);
  EXPECT_LT(unreachable, replans / 2);
}

TEST(DStarLite, AReplanAfterAChangeNearTheRobotExpandsFewerVerticesThanAFreshSearch) {
  std::mt19937_64 rng(11);
  Grid g = test::random_grid(96, 96, 0.2, rng);
  g.set_blocked(0, false);
  g.set_blocked(g.size() - 1, false);
  const Cell goal = g.size() - 1;
  DStarLite d(g, DiagonalRule::only_when_no_obstacle);
  const RunResult first = d.plan(0, goal);
  ASSERT_EQ(first.status, Status::solved);
  const long long before = d.expansions();
  d.update({first.path[6]}, {});
  const RunResult again = d.replan(first.path[1]);
  ASSERT_EQ(again.status, Status::solved);
  const long long repair = d.expansions() - before;

  Grid changed = g;
  changed.set_blocked(first.path[6], true);
  DStarLite fresh(changed, DiagonalRule::only_when_no_obstacle);
  fresh.plan(first.path[1], goal);
  EXPECT_EQ(again.length, fresh.plan(first.path[1], goal).length);
  EXPECT_LT(repair * 10, fresh.expansions() / 2) << repair << " expansions to repair, " << fresh.expansions() / 2
                                                 << " from scratch";
}

TEST(DStarLite, BadCallsAreClearErrors) {
  const Grid g = test::drawn({"....", ".#..", "...."});
  DStarLite d(g, DiagonalRule::always);
  EXPECT_NE(test::refusal_of([&] { d.replan(0); }).find("replan before plan"), std::string::npos);
  EXPECT_NE(test::refusal_of([&] { d.plan(0, g.index(1, 1)); }).find("is an obstacle"), std::string::npos);
  EXPECT_NE(test::refusal_of([&] { d.update({3}, {3}); }).find("both blocked and freed"), std::string::npos);
  EXPECT_NE(test::refusal_of([&] { d.update({99}, {}); }).find("off the map"), std::string::npos);
  EXPECT_EQ(d.grid(), g);  // a refused update changes nothing
  ASSERT_EQ(d.plan(0, 11).status, Status::solved);
  d.update({0}, {});
  EXPECT_NE(test::refusal_of([&] { d.replan(0); }).find("is an obstacle"), std::string::npos);
  d.update({}, {0, g.index(1, 1)});
  EXPECT_EQ(d.replan(0).length, shortest_path(d.grid(), 0, 11, DiagonalRule::always).length);
}

TEST(ExactLength, OrdersAsTheRealNumbersAndTiesAreTies) {
  using detail::ExactLength;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::int64_t> v(-2000, 2000);
  for (int k = 0; k < 20000; ++k) {
    const ExactLength x{v(rng), v(rng)}, y{v(rng), v(rng)};
    const long double dx = x.a + x.b * std::sqrt(2.0L), dy = y.a + y.b * std::sqrt(2.0L);
    ASSERT_EQ(x < y, dx < dy) << x.a << " + " << x.b << " r against " << y.a << " + " << y.b << " r";
    ASSERT_FALSE(x < x);
  }
  // 99 + 70 r is 198 - 0.005: close calls and plain ones, both ways.
  const ExactLength near{99, 70}, far{198, 0};
  EXPECT_TRUE(near < far);
  EXPECT_FALSE(far < near);
  const ExactLength two_three{2, 3}, three_two{3, 2};
  EXPECT_FALSE(two_three < three_two);
  const ExactLength five{5, 0};
  EXPECT_TRUE(five < ExactLength::infinity());
  EXPECT_FALSE(ExactLength::infinity() < ExactLength::infinity());
  const ExactLength one_two{1, 2};
  EXPECT_TRUE((one_two + ExactLength::infinity()).infinite());
}
