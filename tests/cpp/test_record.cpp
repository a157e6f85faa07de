// The one definition of a run's scalar record fields: names, order and the type of each value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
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
                           "ants", "ant_steps", "seconds", "cpu_seconds", "stopped_by"})
    expected.push_back(name);
  types += "sddiiiiidds";
  std::vector<std::string> names;
  std::string got_types;
  for (const Field& f : fields_of(RunResult{})) names.push_back(f.name), got_types += f.type;
  EXPECT_EQ(names, expected);
  EXPECT_EQ(got_types, types);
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
  EXPECT_EQ(field(fs, "seconds").number, r.seconds);
}
