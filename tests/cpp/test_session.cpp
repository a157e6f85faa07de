// The planning session: with reuse = none a replan is a cold plan of its stream's seed, record
// for record; with reuse = path every planner's replans are valid and never shorter than A*'s
// on the changed map; one seed gives one session; bad calls are clear errors.
#include <gtest/gtest.h>

#include <random>

#include "acoga/astar.hpp"
#include "acoga/registry.hpp"
#include "acoga/session.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {

Params small() {
  Params p = test::quick_params(6, 8, 3);
  p.stall = 4;
  return p;
}

Cell free_cell(const Grid& g, std::mt19937_64& rng) {
  std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
  for (;;)
    if (const Cell c = cell(rng); g.free(c)) return c;
}

// Blocks k random free cells off `keep` (the robot's cell and the goal).
std::vector<Cell> random_blocks(const Grid& g, int k, Cell a, Cell b, std::mt19937_64& rng) {
  std::vector<Cell> out;
  while (static_cast<int>(out.size()) < k) {
    const Cell c = free_cell(g, rng);
    if (c != a && c != b && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

}  // namespace

TEST(Session, WithoutReuseAReplanIsAColdPlanOfItsStreamsSeed) {
  std::mt19937_64 rng(4);
  for (const AlgorithmSpec& a : registry()) {
    Grid g = test::random_grid(24, 18, 0.2, rng);
    const Cell start = free_cell(g, rng), goal = free_cell(g, rng);
    Session s(g, a.id, DiagonalRule::only_when_no_obstacle, small(), 77, Reuse::none);
    const PlanOutput first = s.plan(start, goal);
    const PlanOutput cold0 = plan_with(g, start, goal, DiagonalRule::only_when_no_obstacle, a.id, small(), 77);
    EXPECT_EQ(first.result.path, cold0.result.path) << a.name;
    EXPECT_EQ(first.result.history, cold0.result.history) << a.name;
    Cell at = start;
    for (int k = 1; k <= 3; ++k) {
      const std::vector<Cell> blocked = random_blocks(s.grid(), 3, at, goal, rng);
      s.update(blocked, {});
      for (Cell c : blocked) g.set_blocked(c, true);
      at = free_cell(g, rng);
      const PlanOutput r = s.replan(at);
      const PlanOutput cold =
          plan_with(g, at, goal, DiagonalRule::only_when_no_obstacle, a.id, small(), stream_seed(77, static_cast<unsigned>(k)));
      EXPECT_EQ(r.result.seed, stream_seed(77, static_cast<unsigned>(k)));
      EXPECT_EQ(r.result.status, cold.result.status) << a.name << " replan " << k;
      EXPECT_EQ(r.result.path, cold.result.path) << a.name << " replan " << k;
      EXPECT_EQ(r.result.history, cold.result.history) << a.name << " replan " << k;
      EXPECT_EQ(r.result.ant_steps, cold.result.ant_steps) << a.name << " replan " << k;
    }
  }
}

TEST(Session, WhateverItReusesEveryPlannersReplansAreValidAndNoShorterThanAStar) {
  int replans = 0, solved = 0;
  for (Reuse reuse : {Reuse::path, Reuse::keep, Reuse::local})
  for (const AlgorithmSpec& a : registry()) {
    for (DiagonalRule rule : all_diagonal_rules) {
      std::mt19937_64 rng(100 + static_cast<unsigned>(a.id) * 7 + static_cast<unsigned>(rule));
      for (int m = 0; m < 6; ++m) {
        Grid truth = test::random_grid(20, 16, 0.2, rng);
        const Cell goal = free_cell(truth, rng);
        Cell at = free_cell(truth, rng);
        Session s(truth, a.id, rule, small(), static_cast<std::uint64_t>(m), reuse, false);
        PlanOutput r = s.plan(at, goal);
        for (int k = 0; k < 4; ++k) {
          // The robot moves a few cells along its path, then cells ahead of it are blocked.
          if (r.result.status == Status::solved) at = r.result.path[std::min<std::size_t>(r.result.path.size() - 1, 2)];
          const std::vector<Cell> blocked = random_blocks(truth, 4, at, goal, rng);
          for (Cell c : blocked) truth.set_blocked(c, true);
          s.update(blocked, {});
          r = s.replan(at);
          ++replans;
          const ShortestPath best = shortest_path(truth, at, goal, rule);
          if (!best.reachable()) {
            EXPECT_EQ(r.result.status, Status::unreachable) << a.name;
            continue;
          }
          ASSERT_NE(r.result.status, Status::unreachable) << a.name;
          if (r.result.status != Status::solved) continue;
          ++solved;
          const PathCheck check = check_path(truth, MoveTable(truth, rule), at, goal, r.result.path);
          ASSERT_TRUE(check) << a.name << ", " << to_string(rule) << ": " << check.reason;
          EXPECT_GE(r.result.length, best.length - 1e-9) << a.name;
          EXPECT_TRUE(std::isnan(r.result.optimal_length));  // no reference asked for
        }
      }
    }
  }
  EXPECT_GT(solved, replans / 2);
}

TEST(Session, OneSeedGivesOneSession) {
  std::mt19937_64 rng(9);
  const Grid g = test::random_grid(30, 30, 0.25, rng);
  const Cell start = free_cell(g, rng), goal = free_cell(g, rng);
  std::mt19937_64 changes(10);
  const std::vector<Cell> blocked = random_blocks(g, 12, start, goal, changes);
  for (const AlgorithmSpec& a : registry()) {
    auto drive = [&] {
      Session s(g, a.id, DiagonalRule::always, small(), 5, Reuse::path);
      std::vector<RunResult> log{s.plan(start, goal).result};
      s.update(blocked, {});
      log.push_back(s.replan(start).result);
      s.update({}, {blocked[0], blocked[1]});
      log.push_back(s.replan(start).result);
      return log;
    };
    const auto one = drive(), two = drive();
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      EXPECT_EQ(one[i].path, two[i].path) << a.name << " plan " << i;
      EXPECT_EQ(one[i].history, two[i].history) << a.name << " plan " << i;
      EXPECT_EQ(one[i].ant_steps, two[i].ant_steps) << a.name << " plan " << i;
    }
  }
}

TEST(Session, ABlockedGoalIsUnreachableAndBadCallsAreClearErrors) {
  const Grid g = test::drawn({"......", "......", "......"});
  Session s(g, Algorithm::aca, DiagonalRule::always, small(), 0, Reuse::path);
  EXPECT_NE(test::refusal_of([&] { s.replan(0); }).find("replan before plan"), std::string::npos);
  ASSERT_EQ(s.plan(0, 17).result.status, Status::solved);
  EXPECT_NE(test::refusal_of([&] { s.update({3}, {3}); }).find("both blocked and freed"), std::string::npos);
  s.update({17}, {});
  EXPECT_EQ(s.replan(1).result.status, Status::unreachable);
  s.update({1}, {17});
  EXPECT_NE(test::refusal_of([&] { s.replan(1); }).find("is an obstacle"), std::string::npos);
  EXPECT_EQ(s.replan(0).result.status, Status::solved);
  EXPECT_EQ(parse_reuse("path"), Reuse::path);
  EXPECT_NE(test::refusal_of([] { parse_reuse("all"); }).find("expected one of: none, path, keep, local"), std::string::npos);
  EXPECT_NE(test::refusal_of([&] { Session(g, Algorithm::aca, DiagonalRule::always, small(), 0, Reuse::local, true, -1); })
                .find("reset_radius"),
            std::string::npos);
}

// An update patches the session's move table around the cells it changed instead of dropping
// it: after every update of random change sequences, under every rule, the table the next plan
// reads is the one a fresh copy of the map builds.
TEST(Session, AnUpdatePatchesTheMoveTableToWhatARebuildGives) {
  std::mt19937_64 rng(41);
  for (DiagonalRule rule : all_diagonal_rules) {
    for (int m = 0; m < 6; ++m) {
      const Grid truth = test::random_grid(14, 11, 0.2, rng);
      const Cell a = 0, b = truth.size() - 1;
      if (truth.blocked(a) || truth.blocked(b)) continue;
      Session s(truth, Algorithm::sa, rule, small(), static_cast<std::uint64_t>(m), Reuse::path, false);
      s.plan(a, b);
      for (int k = 0; k < 12; ++k) {
        const Cell c = free_cell(s.grid(), rng);
        std::vector<Cell> freed;
        for (int tries = 0; tries < 3; ++tries)
          if (const Cell f = static_cast<Cell>(rng() % static_cast<std::uint64_t>(truth.size()));
              s.grid().blocked(f) && f != c)
            freed.push_back(f);
        if (c == a || c == b) continue;
        s.update({c}, freed);
        const auto cached = s.grid().derived().find<MoveTable>(detail::DerivedCache::moves, static_cast<std::size_t>(rule));
        ASSERT_TRUE(cached) << "the update dropped the table instead of patching it";
        const MoveTable fresh(Grid(s.grid()), rule);
        for (Cell x = 0; x < truth.size(); ++x) ASSERT_EQ(cached->mask(x), fresh.mask(x)) << "cell " << x;
        const RunResult r = s.replan(a).result;
        if (r.status == Status::solved)
          EXPECT_TRUE(check_path(s.grid(), fresh, a, b, r.path)) << to_string(rule) << " map " << m;
        else
          EXPECT_FALSE(shortest_path(s.grid(), a, b, rule).reachable()) << "a reachable goal reported " << to_string(r.status);
      }
    }
  }
}

// With no path to carry over, a replan that cannot reach the goal says so (the labels, which the
// update dropped, built again for it).
TEST(Session, AGoalWalledOffByAnUpdateIsUnreachable) {
  const Grid g = test::drawn({"......", "......", "......"});
  Session s(g, Algorithm::aca, DiagonalRule::always, small(), 0, Reuse::path, false);
  ASSERT_EQ(s.plan(0, 17).result.status, Status::solved);
  s.update({10, 11, 16}, {});
  EXPECT_EQ(s.replan(0).result.status, Status::unreachable);
  s.update({}, {16});
  EXPECT_EQ(s.replan(0).result.status, Status::solved);
}

TEST(Session, ACarriedPathIsThePlannersToBeat) {
  std::mt19937_64 rng(31);
  int compared = 0;
  for (const AlgorithmSpec& a : registry()) {
    for (int m = 0; m < 5; ++m) {
      const Grid g = test::random_grid(40, 30, 0.15, rng);
      const Cell start = free_cell(g, rng), goal = free_cell(g, rng);
      Session s(g, a.id, DiagonalRule::only_when_no_obstacle, small(), 3, Reuse::path, false);
      const PlanOutput first = s.plan(start, goal);
      if (first.result.status != Status::solved || first.result.path.size() < 4) continue;
      const Path& path = first.result.path;
      const double suffix = path_length(g, Path(path.begin() + 2, path.end()));
      const PlanOutput w = s.replan(path[2]);
      ASSERT_EQ(w.result.status, Status::solved) << a.name;
      EXPECT_LE(w.result.length, suffix + 1e-9) << a.name;  // offered before the first row
      ++compared;
    }
  }
  EXPECT_GT(compared, 10);
}

TEST(Session, WarmPathsTakeTheCorridorsPlaceSoItsPhaseNeitherDrawsNorFences) {
  std::mt19937_64 rng(41);
  for (const AlgorithmSpec& a : registry()) {
    const Grid g = test::random_grid(48, 40, 0.15, rng);
    const Cell start = free_cell(g, rng), goal = free_cell(g, rng);
    const ShortestPath some = shortest_path(g, start, goal);
    if (!some.reachable()) continue;
    const std::vector<Path> warm{some.path};
    Params on = small(), off = small();
    off.corridor = Corridor::off;
    auto run = [&](const Params& p) {
      Problem problem(g, start, goal);
      problem.set_warm_paths(&warm);
      PlanOptions options;
      options.reference = false;
      return detail::run_timed(detail::Stopwatch{}, problem, a.id, p, 9, options, nullptr).result;
    };
    const RunResult x = run(on), y = run(off);
    EXPECT_EQ(x.path, y.path) << a.name;
    EXPECT_EQ(x.history, y.history) << a.name;
    EXPECT_EQ(x.ant_steps, y.ant_steps) << a.name;
    EXPECT_LE(x.length, some.length + 1e-9) << a.name;
  }
}

TEST(Session, KeepHandsTheFieldAndThePopulationOverAndLocalIsKeepWhereNothingChanged) {
  std::mt19937_64 rng(52);
  for (const AlgorithmSpec& a : registry()) {
    int differ = 0, runs = 0;
    for (int m = 0; m < 6; ++m) {
      const Grid g = test::random_grid(36, 28, 0.2, rng);
      const Cell start = free_cell(g, rng), goal = free_cell(g, rng);
      auto second = [&](Reuse reuse) {
        Session s(g, a.id, DiagonalRule::only_when_no_obstacle, small(), static_cast<std::uint64_t>(m), reuse, false);
        const PlanOutput first = s.plan(start, goal);
        const Cell here = first.result.path.size() > 3 ? first.result.path[3] : start;
        return s.replan(here).result;
      };
      const RunResult path = second(Reuse::path), keep = second(Reuse::keep), local = second(Reuse::local);
      if (path.status != Status::solved) continue;
      ++runs;
      EXPECT_EQ(keep.path, local.path) << a.name;  // no update: nothing near a change to reset
      EXPECT_EQ(keep.history, local.history) << a.name;
      differ += !(keep.history == path.history) || keep.ant_steps != path.ant_steps;
    }
    // What the planner learnt changes the replans (the field the colonies walk on, the GA's
    // first population): in most of the runs. SA's current solution is mostly its best path by
    // the run's end, which `path` hands over already: nothing to require of it.
    if (a.pheromone || a.population) {
      EXPECT_GE(differ, runs / 2) << a.name << ": keep and path replanned alike in " << runs - differ << " of " << runs;
    }
  }
}

TEST(PheromoneField, WhatASessionKeepsLoadsBackAsItWas) {
  std::mt19937_64 rng(8);
  const Grid g = test::random_grid(30, 30, 0.1, rng);
  const Problem problem(g, 0, g.size() - 1);
  const ops::PheromoneLevels levels = ops::resolve_levels(problem, ops::LevelsConfig::of(Params{}));
  ops::CompactPheromoneField tau(g.size(), levels);
  std::uniform_int_distribution<Cell> cell(0, g.size() - 1);
  for (int k = 0; k < 300; ++k) tau.set(cell(rng), k % 8, levels.tau0 * (1 + 0.01 * (k % 17)));
  const SparseField kept = tau.touched();
  EXPECT_LE(kept.cells.size(), 300u);
  EXPECT_GT(kept.cells.size(), 200u);
  ops::CompactPheromoneField back(g.size(), levels);
  back.load(kept);
  EXPECT_TRUE((back.values() == tau.values()).all());
}
