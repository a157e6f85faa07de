// The four planners behind one interface: plan() runs each name's type, and the final pheromone
// field is handed out only on request, and only by the colonies.
#include <gtest/gtest.h>

#include "acoga/io/movingai.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
Params quick() { return test::quick_params(8, 6, 4); }

template <class A>
PlanOutput run_directly(const Problem& problem, const Params& p, std::uint64_t seed, bool keep = true) {
  PlanOutput out;
  Rng rng(seed);
  A{}.run(problem, p, rng, out.result, keep ? &out.pheromone : nullptr);
  return out;
}

void expect_same(const PlanOutput& a, const PlanOutput& b) {
  EXPECT_EQ(a.result.path, b.result.path);
  EXPECT_EQ(a.result.length, b.result.length);
  EXPECT_EQ(a.result.found_iteration, b.result.found_iteration);
  EXPECT_EQ(a.result.ga_generations, b.result.ga_generations);
  EXPECT_EQ(a.result.ants, b.result.ants);
  EXPECT_EQ(a.result.ant_steps, b.result.ant_steps);
  EXPECT_TRUE(a.result.history == b.result.history);
  ASSERT_EQ(a.pheromone.rows(), b.pheromone.rows());
  EXPECT_TRUE((a.pheromone == b.pheromone).all());
}

struct Case {
  Algorithm algorithm;
  PlanOutput (*direct)(const Problem&, const Params&, std::uint64_t, bool);
};

const Case cases[] = {
    {Algorithm::ga, &run_directly<algorithms::GeneticAlgorithm>},
    {Algorithm::aca, &run_directly<algorithms::AntColony<>>},
    {Algorithm::ga_aca, &run_directly<algorithms::GaAca>},
    {Algorithm::aca_ga, &run_directly<algorithms::AcaGa>},
};
}  // namespace

TEST(Algorithms, PlanRunsEachNamesTypeWithTheSeedsRng) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.algorithm)));
    expect_same(plan_with(problem, c.algorithm, quick(), 5, PlanOptions{true}), c.direct(problem, quick(), 5, true));
  }
}

TEST(Algorithms, OnlyTheColoniesHandOutTheFinalFieldAndOnlyWhenAsked) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.algorithm)));
    const PlanOutput kept = c.direct(problem, quick(), 2, true);
    const PlanOutput not_kept = c.direct(problem, quick(), 2, false);
    EXPECT_EQ(kept.pheromone.rows(), c.algorithm == Algorithm::ga ? 0 : g.size());
    EXPECT_EQ(not_kept.pheromone.size(), 0);
    EXPECT_EQ(kept.result.path, not_kept.result.path);  // asking changes nothing else
    EXPECT_TRUE(kept.result.history == not_kept.result.history);
  }
}

TEST(Algorithms, EachFillsItsCountsAndPhases) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  const Params p = quick();
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.algorithm)));
    const RunResult r = c.direct(problem, p, 1, false).result;
    const bool ga = c.algorithm == Algorithm::ga, hybrid = c.algorithm == Algorithm::ga_aca;
    EXPECT_EQ(r.ga_generations, ga ? p.iterations : hybrid ? p.generations : 0);
    EXPECT_EQ(r.ants, ga ? p.population : p.ants);
    EXPECT_EQ(r.history.size(), std::size_t(p.iterations + (hybrid ? p.generations : 0)));
    EXPECT_EQ(r.ant_steps == 0, ga && p.ga_init == GaInit::walk);  // ga_init = colony: the population's ants
  }
}
