// Snapshots of a run (result.hpp, recorded by algorithms/recorder.hpp): which rows they hold,
// what each holds, that they change nothing the run computes, and their memory bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "acoga/io/movingai.hpp"
#include "acoga/memory.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
// 5 iterations (generations for the GA), GA-ACA's GA phase 3 generations long.
Params quick() { return test::quick_params(8, 5, 3); }

PlanOptions snapshot_every(int every, bool keep_pheromone = false) {
  PlanOptions o(keep_pheromone);
  o.snapshots.every = every;
  return o;
}

std::vector<int> iterations_of(const RunResult& r) {
  std::vector<int> out;
  for (const Snapshot& s : r.snapshots.frames) out.push_back(s.iteration);
  return out;
}

Grid map04() { return io::read_map(test::repo_path("maps/map04.map")); }
}  // namespace

TEST(Snapshots, NoneUnlessAsked) {
  const Grid g = map04();
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (Algorithm a : all_algorithms()) {
    const RunResult r = plan(problem, a, quick(), 3);
    EXPECT_TRUE(r.snapshots.frames.empty());
    EXPECT_EQ(r.snapshots.bytes, 0);
  }
}

TEST(Snapshots, EveryNthRowAndTheLastOfEachPhase) {
  const Grid g = map04();
  const Problem problem(g, 0, 99, DiagonalRule::always);
  // GA-ACA's rows 1-3 are its GA phase, 4-8 its colony: row 3 ends a phase, row 8 the run.
  const std::vector<std::pair<Algorithm, std::vector<int>>> expected = {
      {Algorithm::ga, {2, 4, 5}}, {Algorithm::aca, {2, 4, 5}}, {Algorithm::ga_aca, {2, 3, 4, 6, 8}},
      {Algorithm::aca_ga, {2, 4, 5}}};
  for (const auto& [a, rows] : expected) {
    SCOPED_TRACE(std::string(to_string(a)));
    const RunResult r = plan_with(problem, a, quick(), 7, snapshot_every(2)).result;
    ASSERT_EQ(r.status, Status::solved);
    EXPECT_EQ(iterations_of(r), rows);
    for (const Snapshot& s : r.snapshots.frames)
      EXPECT_EQ(static_cast<std::uint8_t>(s.phase), r.history.phase[static_cast<std::size_t>(s.iteration - 1)]);
    EXPECT_FALSE(r.snapshots.truncated);
    EXPECT_GT(r.snapshots.bytes, 0);
  }
  // every = 1: every row; every above the rows: the last of each phase alone.
  EXPECT_EQ(iterations_of(plan_with(problem, Algorithm::aca, quick(), 7, snapshot_every(1)).result),
            (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(iterations_of(plan_with(problem, Algorithm::ga_aca, quick(), 7, snapshot_every(50)).result),
            (std::vector<int>{3, 8}));
}

TEST(Snapshots, AStalledRunKeepsItsLastRow) {
  const Grid g = map04();
  const Problem problem(g, 0, 99, DiagonalRule::always);
  Params p = quick();
  p.iterations = 200;
  p.stall = 2;
  const RunResult r = plan_with(problem, Algorithm::aca, p, 1, snapshot_every(7)).result;
  ASSERT_EQ(r.stopped_by, StopReason::stall);
  ASSERT_FALSE(r.snapshots.frames.empty());
  EXPECT_EQ(r.snapshots.frames.back().iteration, static_cast<int>(r.history.size()));
}

// The same seed with and without snapshots: the same result, history and final field, on a
// map small enough to be filled at once and on one whose field is filled block by block.
TEST(Snapshots, ChangeNothingTheRunComputes) {
  const Grid small = map04();
  const Grid room = io::read_map(test::repo_path("maps/benchmarks/movingai/64room_005.map"));
  const auto scen = io::read_scenarios(test::repo_path("maps/benchmarks/movingai/64room_005.map.scen"));
  const io::Scenario& q = scen.back();
  const Problem problems[] = {Problem(small, 0, 99, DiagonalRule::always),
                              Problem(room, q.start_cell(room), q.goal_cell(room))};
  for (const Problem& problem : problems) {
    for (Algorithm a : all_algorithms()) {
      SCOPED_TRACE(std::string(to_string(a)) + " on " + std::to_string(problem.grid().width()));
      const PlanOutput plain = plan_with(problem, a, quick(), 11, PlanOptions{true});
      const PlanOutput shot = plan_with(problem, a, quick(), 11, snapshot_every(1, true));
      ASSERT_FALSE(shot.result.snapshots.frames.empty());
      EXPECT_EQ(plain.result.path, shot.result.path);
      EXPECT_EQ(plain.result.length, shot.result.length);
      EXPECT_EQ(plain.result.found_iteration, shot.result.found_iteration);
      EXPECT_EQ(plain.result.ga_generations, shot.result.ga_generations);
      EXPECT_EQ(plain.result.ant_steps, shot.result.ant_steps);
      EXPECT_EQ(plain.result.stopped_by, shot.result.stopped_by);
      EXPECT_TRUE(plain.result.history == shot.result.history);
      ASSERT_EQ(plain.pheromone.rows(), shot.pheromone.rows());
      EXPECT_TRUE((plain.pheromone == shot.pheromone).all());
    }
  }
}

TEST(Snapshots, ColonyRowsHoldTheFieldOneFloatACell) {
  const Grid g = map04();
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (Algorithm a : {Algorithm::aca, Algorithm::aca_ga, Algorithm::ga_aca}) {
    SCOPED_TRACE(std::string(to_string(a)));
    const PlanOutput out = plan_with(problem, a, quick(), 5, snapshot_every(1, true));
    const RunResult& r = out.result;
    const ops::PheromoneLevels levels = ops::resolve_levels(problem, ops::LevelsConfig::of(quick()));
    for (const Snapshot& s : r.snapshots.frames) {
      const std::size_t row = static_cast<std::size_t>(s.iteration - 1);
      if (s.phase == Phase::ga) continue;
      ASSERT_EQ(s.pheromone.size(), static_cast<std::size_t>(g.size()));
      EXPECT_TRUE(s.population.empty());
      for (float v : s.pheromone) {
        EXPECT_GE(v, static_cast<float>(levels.tau_min));
        EXPECT_LE(v, static_cast<float>(levels.tau_max));
      }
      // The row's paths: lengths as the history has them.
      if (!s.iteration_best.empty()) {
        EXPECT_NEAR(path_length(g, s.iteration_best), r.history.iteration_best[row], 1e-9);
      }
      ASSERT_FALSE(s.best.empty());
      EXPECT_NEAR(path_length(g, s.best), r.history.best[row], 1e-9);
    }
    // The last row's field is the final field reduced: the largest outgoing value of each cell.
    const Snapshot& last = r.snapshots.frames.back();
    ASSERT_EQ(last.iteration, static_cast<int>(r.history.size()));
    for (Cell c = 0; c < g.size(); ++c)
      EXPECT_EQ(last.pheromone[static_cast<std::size_t>(c)], static_cast<float>(out.pheromone.row(c).maxCoeff()));
    EXPECT_EQ(last.best, r.path);
  }
}

TEST(Snapshots, GaRowsHoldThePopulation) {
  const Grid g = map04();
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (Algorithm a : {Algorithm::ga, Algorithm::ga_aca}) {
    SCOPED_TRACE(std::string(to_string(a)));
    const RunResult r = plan_with(problem, a, quick(), 9, snapshot_every(1)).result;
    int ga_frames = 0;
    for (const Snapshot& s : r.snapshots.frames) {
      if (s.phase != Phase::ga) continue;
      ++ga_frames;
      EXPECT_TRUE(s.pheromone.empty());
      ASSERT_EQ(s.population.size(), static_cast<std::size_t>(quick().population));
      double shortest = 1e300;
      for (const Path& path : s.population) {
        EXPECT_TRUE(check_path(g, problem.moves(), problem.start(), problem.goal(), path).valid);
        shortest = std::min(shortest, path_length(g, path));
      }
      // The row's best is the population's shortest, as the history has it.
      const std::size_t row = static_cast<std::size_t>(s.iteration - 1);
      EXPECT_NEAR(path_length(g, s.iteration_best), shortest, 1e-9);
      EXPECT_NEAR(shortest, r.history.iteration_best[row], 1e-9);
      EXPECT_NE(std::find(s.population.begin(), s.population.end(), s.iteration_best), s.population.end());
    }
    EXPECT_EQ(ga_frames, a == Algorithm::ga ? quick().iterations : quick().generations);
  }
}

TEST(Snapshots, TheirMemoryIsEstimatedAndRefusedOverTheLimit) {
  const Grid g = map04();
  const Problem problem(g, 0, 99, DiagonalRule::always);
  const Params p = quick();
  // ACA, every 2 over 5 rows: 5 / 2 + 1 = 3 frames of a field (4 bytes a cell) and two paths.
  const double path = 4.0 * (10 + 10);
  EXPECT_DOUBLE_EQ(snapshot_bytes(g, Algorithm::aca, p, 2), 3 * (4.0 * 100 + 2 * path));
  EXPECT_DOUBLE_EQ(snapshot_bytes(g, Algorithm::ga, p, 2), 3 * (p.population + 2) * path);
  EXPECT_DOUBLE_EQ(snapshot_bytes(g, Algorithm::ga_aca, p, 2),
                   (3 / 2 + 1) * (p.population + 2) * path + 3 * (4.0 * 100 + 2 * path));
  EXPECT_EQ(snapshot_bytes(g, Algorithm::aca, p, 0), 0);

  PlanOptions o = snapshot_every(1);
  o.snapshots.max_bytes = 1000;
  try {
    plan_with(problem, Algorithm::aca, p, 0, o);
    FAIL() << "expected a refusal";
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("snapshots every 1 rows would need about"), std::string::npos) << what;
    EXPECT_NE(what.find("limit of 0.001 MB"), std::string::npos) << what;
  }
  o.snapshots.every = -1;
  o.snapshots.max_bytes = 1e9;
  EXPECT_THROW(plan_with(problem, Algorithm::aca, p, 0, o), InvalidArgument);
  o.snapshots.every = 1;
  o.snapshots.max_bytes = 0;
  EXPECT_THROW(plan_with(problem, Algorithm::aca, p, 0, o), InvalidArgument);
}

// A run whose snapshots outgrow the limit (paths longer than the estimate took) keeps those
// taken so far and says so.
TEST(Snapshots, StopAtTheLimitDuringARun) {
  const Grid g = map04();
  RunResult r;
  r.snapshots.options.every = 1;
  const ops::CompactPheromoneField tau(g.size(), {0.1, 0.01, 1.0});
  {
    Snapshot probe;
    probe.pheromone.resize(static_cast<std::size_t>(g.size()));
    r.snapshots.options.max_bytes = 1.5 * algorithms::Recorder::snapshot_bytes(probe);
  }
  algorithms::Recorder rec(r, quick());
  rec.begin_phase();
  for (int i = 0; i < 3; ++i) {
    rec.end_iteration(1, 1, 0, Phase::aca);
    if (rec.snapshot_due()) rec.snapshot_colony(tau, nullptr);
  }
  EXPECT_EQ(r.snapshots.frames.size(), 1u);
  EXPECT_TRUE(r.snapshots.truncated);
  EXPECT_FALSE(rec.snapshot_pending());
  EXPECT_LE(r.snapshots.bytes, r.snapshots.options.max_bytes);
}

// Reading the field for a snapshot fills no block a run has not reached.
TEST(Snapshots, ReadingTheFieldFillsNothing) {
  const Cell cells = 64 * 64;  // 128 KB of floats: filled block by block
  ops::CompactPheromoneField tau(cells, {0.1, 0.01, 1.0});
  ASSERT_FALSE(tau.covers_all());
  tau.deposit(0, 0, 0.5);
  RunResult r;
  r.snapshots.options.every = 1;
  algorithms::Recorder rec(r, quick());
  rec.begin_phase();
  rec.end_iteration(1, 1, 0, Phase::aca);
  rec.snapshot_colony(tau, nullptr);
  EXPECT_FALSE(tau.covers_all());
  ASSERT_EQ(r.snapshots.frames.size(), 1u);
  const std::vector<float>& f = r.snapshots.frames[0].pheromone;
  EXPECT_FLOAT_EQ(f[0], 0.6f);
  EXPECT_FLOAT_EQ(f[static_cast<std::size_t>(cells - 1)], 0.1f);  // an untouched block reads tau0
}
