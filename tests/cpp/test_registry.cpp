// The planners' registry (registry.hpp): what it says of each planner is checked against what
// the planner does.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "acoga/io/movingai.hpp"
#include "acoga/memory.hpp"
#include "acoga/planner.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
Params quick() { return test::quick_params(8, 12, 4); }

bool same(const RunResult& a, const RunResult& b) {
  return a.path == b.path && a.length == b.length && a.history == b.history && a.ant_steps == b.ant_steps;
}

// Another valid value of the parameter: the next choice, the next whole number in range, or a
// different real in range.
void change(Params& p, const ParamSpec& s) {
  const double v = s.get(p);
  switch (s.kind) {
    case ParamSpec::Kind::choice: s.set(p, double((static_cast<int>(v) + 1) % s.choice_count())); return;
    case ParamSpec::Kind::integer: s.set(p, v + 1 <= s.max ? v + 1 : v - 1); return;
    case ParamSpec::Kind::real: s.set(p, v > 0 ? v / 2 : std::min(s.max, 0.05)); return;
  }
}
}  // namespace

TEST(Registry, NamesAndLabelsAreUniqueAndParseBack) {
  std::set<std::string> names, labels;
  for (const AlgorithmSpec& s : registry()) {
    EXPECT_TRUE(names.insert(std::string(s.name)).second) << s.name;
    EXPECT_TRUE(labels.insert(std::string(s.label)).second) << s.label;
    EXPECT_EQ(parse_algorithm(s.name), s.id);
    EXPECT_EQ(&spec(s.id), &s);
    EXPECT_FALSE(s.summary.empty());
    ASSERT_GE(s.phase_count, 1);
    for (int i = 0; i < s.phase_count; ++i) EXPECT_NO_THROW(param_spec(s.phases[static_cast<std::size_t>(i)].rows));
  }
  EXPECT_EQ(all_algorithms().size(), registry().size());
}

TEST(Registry, EveryParameterNamedIsOneOfTheTable) {
  std::set<std::string> known;
  for (const ParamSpec& s : param_specs()) known.insert(std::string(s.name));
  for (const AlgorithmSpec& a : registry())
    for (std::string_view group : a.params)
      for (std::size_t i = 0; i < group.size();) {
        const std::size_t end = std::min(group.find(' ', i), group.size());
        EXPECT_TRUE(known.count(std::string(group.substr(i, end - i)))) << a.name << ": " << group.substr(i, end - i);
        i = end + 1;
      }
}

// A parameter the registry does not list for a planner leaves its every result as it was.
TEST(Registry, AParameterAPlannerDoesNotReadChangesNothing) {
  const Grid g = io::read_map(test::repo_path("maps/map05.map"));
  const Problem problem(g, 5, 95, DiagonalRule::always);
  int changed_params = 0;
  for (const AlgorithmSpec& a : registry()) {
    const RunResult base = plan(problem, a.id, quick(), 3);
    for (const ParamSpec& s : param_specs()) {
      if (reads_param(a, s.name)) continue;
      Params p = quick();
      change(p, s);
      ASSERT_NE(s.get(p), s.get(quick())) << s.name;
      validate(p);
      EXPECT_TRUE(same(plan(problem, a.id, p, 3), base)) << a.name << " changed with " << s.name;
      ++changed_params;
    }
  }
  EXPECT_GT(changed_params, 0);
}

// The phases run in the declared order, each within its rows; a planner with a field keeps one.
TEST(Registry, PhasesAndFieldAreAsDeclared) {
  const Grid g = io::read_map(test::repo_path("maps/map04.map"));
  const Problem problem(g, 0, 99, DiagonalRule::always);
  for (const AlgorithmSpec& a : registry()) {
    const Params p = quick();
    const PlanOutput out = plan_with(problem, a.id, p, 1, PlanOptions{true});
    const History& h = out.result.history;
    std::size_t row = 0;
    for (int i = 0; i < a.phase_count; ++i) {
      const PhaseSpec& phase = a.phases[static_cast<std::size_t>(i)];
      const auto rows = static_cast<std::size_t>(param_spec(phase.rows).get(p));
      std::size_t n = 0;
      while (row < h.size() && h.phase[row] == static_cast<std::uint8_t>(phase.kind) && n < rows) ++row, ++n;
      EXPECT_GE(n, 1u) << a.name << " phase " << i;
    }
    EXPECT_EQ(row, h.size()) << a.name << ": rows outside its declared phases";
    EXPECT_EQ(out.pheromone.size() > 0, a.pheromone) << a.name;
  }
}
