// What docs/threads.md promises about threads, exercised with real concurrency so that the
// ThreadSanitizer build (build/tsan, tests/run_all.sh) has something to catch: plan_many on
// several threads for every algorithm (the path the Python bindings take after releasing the
// GIL), plan and A* from many threads on one shared Grid and one shared Problem, and one
// RunResult read from several threads. In the other builds these are plain equality tests.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "acoga/io/movingai.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
Params small() { return test::quick_params(8, 10, 3); }
using test::seeds;

bool same(const RunResult& a, const RunResult& b) {
  return a.status == b.status && a.path == b.path && a.length == b.length && a.found_iteration == b.found_iteration &&
         a.ant_steps == b.ant_steps && a.history == b.history;
}

// Runs f(i) on n threads at once; they start together so that their work overlaps.
template <class F>
void on_threads(int n, F f) {
  std::atomic<int> ready{0};
  std::vector<std::thread> pool;
  for (int i = 0; i < n; ++i)
    pool.emplace_back([&, i] {
      ready.fetch_add(1);
      while (ready.load() < n) std::this_thread::yield();
      f(i);
    });
  for (auto& t : pool) t.join();
}
}  // namespace

TEST(Concurrency, PlanManyOnSeveralThreadsEqualsOneThreadForEveryAlgorithm) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (Algorithm a : all_algorithms()) {
    const auto one = plan_many(problem, a, small(), seeds(6), 1);
    for (int threads : {2, 4}) {
      const auto many = plan_many(problem, a, small(), seeds(6), threads);
      ASSERT_EQ(many.size(), one.size());
      for (std::size_t i = 0; i < one.size(); ++i)
        EXPECT_TRUE(same(many[i].result, one[i].result)) << to_string(a) << " seed " << i << " threads " << threads;
    }
  }
}

TEST(Concurrency, PlanManyKeepsPheromoneAndReportsEachRunOnceAcrossThreads) {
  const Grid g = io::read_map(test::repo_path("maps/map02.map"));
  const Problem problem(g, 0, 99, DiagonalRule::only_when_no_obstacle);
  PlanOptions options(true);
  std::vector<int> reported(8, 0);  // written only under plan_many's report lock
  options.on_run_done = [&](const RunResult& r) { ++reported[static_cast<std::size_t>(r.seed)]; };
  const auto out = plan_many(problem, Algorithm::aca_ga, small(), seeds(8), 3, options);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(reported[i], 1) << "seed " << i;
    EXPECT_EQ(out[i].pheromone.rows(), g.size());
    const auto alone = plan_with(problem, Algorithm::aca_ga, small(), i, PlanOptions(true));
    EXPECT_TRUE((alone.pheromone == out[i].pheromone).all()) << "seed " << i;
  }
}

TEST(Concurrency, AnErrorOnOneThreadStopsPlanManyAndIsRethrown) {
  const Grid g = io::read_map(test::repo_path("maps/map01.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  PlanOptions options;
  options.on_run_done = [](const RunResult& r) {
    if (r.seed == 3) throw std::runtime_error("stop at seed 3");
  };
  EXPECT_THROW(plan_many(problem, Algorithm::aca, small(), seeds(12), 3, options), std::runtime_error);
}

TEST(Concurrency, ThreadsSharingOneGridEachWithItsOwnProblem) {
  // What two Python threads calling acoga.plan on one Grid do: each call builds its Problem.
  const Grid g = io::read_map(test::repo_path("maps/benchmarks/movingai/random-32-32-10.map"));
  const Cell start = g.index(1, 1), goal = g.index(28, 27);
  ASSERT_TRUE(g.free(start) && g.free(goal));
  const int n = static_cast<int>(all_algorithms().size());
  std::vector<RunResult> got(n);
  std::vector<ShortestPath> astar(n);
  on_threads(n, [&](int i) {
    const Problem own(g, start, goal, all_diagonal_rules[static_cast<std::size_t>(i) % all_diagonal_rules.size()]);
    got[static_cast<std::size_t>(i)] = plan(own, all_algorithms()[static_cast<std::size_t>(i)], small(), 7);
    astar[static_cast<std::size_t>(i)] = shortest_path(g, own.moves(), start, goal);
  });
  for (int i = 0; i < n; ++i) {
    const Problem own(g, start, goal, all_diagonal_rules[static_cast<std::size_t>(i) % all_diagonal_rules.size()]);
    EXPECT_TRUE(same(got[static_cast<std::size_t>(i)], plan(own, all_algorithms()[static_cast<std::size_t>(i)], small(), 7)));
    EXPECT_EQ(astar[static_cast<std::size_t>(i)].length, shortest_path(g, own.moves(), start, goal).length);
  }
}

TEST(Concurrency, ThreadsSharingOneProblemAndReadingOneResult) {
  const Grid g = io::read_map(test::repo_path("maps/map05.map"));
  const Problem problem(g, 5, 95, DiagonalRule::always);
  const RunResult shared = plan(problem, Algorithm::ga_aca, small(), 1);
  const int n = static_cast<int>(all_algorithms().size());
  std::vector<RunResult> got(n);
  std::vector<int> checked(n, 0);
  on_threads(n, [&](int i) {
    got[static_cast<std::size_t>(i)] = plan(problem, all_algorithms()[static_cast<std::size_t>(i)], small(), 1);
    // Reading one result from several threads: its path, history and record fields.
    checked[static_cast<std::size_t>(i)] =
        bool(check_path(g, problem.moves(), 5, 95, shared.path)) && path_length(g, shared.path) == shared.length &&
        shared.history.size() == 13u;
  });
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(same(got[static_cast<std::size_t>(i)], plan(problem, all_algorithms()[static_cast<std::size_t>(i)], small(), 1)));
    EXPECT_TRUE(checked[static_cast<std::size_t>(i)]);
  }
}

// Proof that the ThreadSanitizer build reports races: a deliberate one. Disabled; tests/run_all.sh
// runs it alone in build/tsan and requires it to fail with a race report.
TEST(Concurrency, DISABLED_TsanCanaryUnsynchronisedCounter) {
  long counter = 0;
  on_threads(2, [&](int) {
    for (int k = 0; k < 1000; ++k) counter = counter + 1;
  });
  EXPECT_GT(counter, 0);
}
