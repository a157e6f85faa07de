// The one definition of a run's scalar record fields: names, order and the type of each value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "acoga/planner.hpp"
#include "acoga/record.hpp"

using namespace acoga;

namespace {
struct Field {
  std::string name;
  char type;  // 'u' seed, 'i' long long, 'd' double, 's' text
  std::string text;
  double number = std::nan("");
};

std::vector<Field> fields_of(const RunResult& r) {
  std::vector<Field> out;
  visit_record(r, [&](std::string_view name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    Field f{std::string(name), '?', {}};
    if constexpr (std::is_same_v<T, std::uint64_t>) f.type = 'u', f.number = double(value);
    else if constexpr (std::is_same_v<T, long long>) f.type = 'i', f.number = double(value);
    else if constexpr (std::is_same_v<T, double>) f.type = 'd', f.number = value;
    else if constexpr (std::is_same_v<T, std::string_view>) f.type = 's', f.text = std::string(value);
    out.push_back(f);
  });
  return out;
}

const Field& field(const std::vector<Field>& fs, const std::string& name) {
  for (const Field& f : fs)
    if (f.name == name) return f;
  throw std::runtime_error("no field " + name);
}
}  // namespace

TEST(Record, FieldsInTheirOrderWithTheirTypes) {
  std::vector<std::string> expected = {"seed", "diagonal"};
  std::string types = "us";
  for (const ParamSpec& s : param_specs()) {
    expected.push_back("param_" + std::string(s.name));
    types += s.kind == ParamSpec::Kind::choice ? 's' : s.kind == ParamSpec::Kind::integer ? 'i' : 'd';
  }
  for (const char* name : {"status", "length", "optimal_length", "found_iteration", "iterations", "ga_generations",
                           "ants", "ant_steps", "walks", "walk_steps", "walks_cut", "seconds", "cpu_seconds", "reference_seconds",
                           "reference_cpu_seconds", "stopped_by"})
    expected.push_back(name);
  types += "sddiiiiiiiidddds";
  std::vector<std::string> names;
  std::string got_types;
  for (const Field& f : fields_of(RunResult{})) names.push_back(f.name), got_types += f.type;
  EXPECT_EQ(names, expected);
  EXPECT_EQ(got_types, types);
  std::vector<std::string> timing;
  for (const RecordField& f : record_fields)
    if (f.timing) timing.emplace_back(f.name);
  EXPECT_EQ(timing, (std::vector<std::string>{"seconds", "cpu_seconds", "reference_seconds", "reference_cpu_seconds"}));
}

TEST(Record, ValuesAreTheRunsOwn) {
  const Grid g(8, 8);
  const Problem problem(g, 0, 63, DiagonalRule::never);
  Params p;
  p.ants = 6;
  p.iterations = 4;
  p.pheromone = PheromoneModel::mmas;
  const RunResult r = plan(problem, Algorithm::aca, p, 17);
  const std::vector<Field> fs = fields_of(r);
  EXPECT_EQ(field(fs, "seed").number, 17);
  EXPECT_EQ(field(fs, "diagonal").text, "never");
  EXPECT_EQ(field(fs, "param_ants").number, 6);
  EXPECT_EQ(field(fs, "param_rho").number, p.rho);
  EXPECT_EQ(field(fs, "param_pheromone").text, "mmas");
  EXPECT_EQ(field(fs, "status").text, "solved");
  EXPECT_EQ(field(fs, "length").number, r.length);
  EXPECT_EQ(field(fs, "optimal_length").number, 14);
  EXPECT_EQ(field(fs, "found_iteration").number, r.found_iteration);
  EXPECT_EQ(field(fs, "iterations").number, 4);
  EXPECT_EQ(field(fs, "ga_generations").number, 0);
  EXPECT_EQ(field(fs, "ants").number, 6);
  EXPECT_EQ(field(fs, "ant_steps").number, double(r.ant_steps));
  EXPECT_EQ(field(fs, "walks").number, double(r.walks));
  EXPECT_EQ(field(fs, "walk_steps").number, double(r.walk_steps));
  EXPECT_EQ(field(fs, "walks_cut").number, double(r.walks_cut));
  EXPECT_EQ(field(fs, "seconds").number, r.seconds);
}

TEST(Record, HistoryColumnsAreVisitedInTheTablesOrder) {
  History h;
  h.best = {3, 2};
  h.iteration_best = {3, 2.5};
  h.mean = {4, std::nan("")};
  h.arrived = {5, 0};
  h.phase = {0, 1};
  h.cpu_seconds = {0.5, 0.75};
  std::vector<std::string> names;
  std::vector<std::size_t> sizes;
  visit_history(h, [&](std::string_view name, const auto& column) {
    names.emplace_back(name);
    sizes.push_back(column.size());
  });
  EXPECT_EQ(names, (std::vector<std::string>{"best", "iteration_best", "mean", "arrived", "phase", "cpu_seconds"}));
  EXPECT_EQ(sizes, (std::vector<std::size_t>(6, 2)));
}

TEST(Record, RelativeGapAndItsEdges) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(relative_gap(3, 2), 0.5);
  EXPECT_EQ(relative_gap(2, 2), 0);
  EXPECT_EQ(relative_gap(inf, 2), inf);    // no path
  EXPECT_EQ(relative_gap(inf, inf), inf);  // unreachable: no path either
  EXPECT_TRUE(std::isnan(relative_gap(0, 0)));
  EXPECT_TRUE(std::isnan(relative_gap(2, inf)));
}

TEST(Record, ArrivalRateIsPerRowOverThatRowsWalkers) {
  // A GA row over the population (20), colony rows over the ants (10).
  EXPECT_DOUBLE_EQ(arrival_rate({10, 5, 10}, {0, 1, 1}, 20, 10), (0.5 + 0.5 + 1.0) / 3);
  EXPECT_TRUE(std::isnan(arrival_rate({}, {}, 20, 10)));
  EXPECT_TRUE(std::isnan(arrival_rate({3}, {1}, 20, 0)));
  EXPECT_TRUE(std::isnan(arrival_rate({3, 4}, {1}, 20, 10)));
}
