#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "acoga/params.hpp"

using namespace acoga;

namespace {
std::string error_of(void (*f)()) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Params, TableNamesAreUniqueAndCoverTheThesisNames) {
  std::set<std::string_view> names;
  for (const auto& s : param_specs()) EXPECT_TRUE(names.insert(s.name).second) << s.name;
  for (const char* n : {"ants", "iterations", "alpha", "beta", "rho", "q0", "C", "Q", "tau0", "tau_min", "tau_max",
                        "crossover_rate", "mutation_rate", "population", "generations", "dead_end"})
    EXPECT_TRUE(names.count(n)) << n;
}

TEST(Params, DefaultsAndPresetsAreValid) {
  EXPECT_NO_THROW(validate(Params{}));
  const Params t = preset("thesis");
  EXPECT_NO_THROW(validate(t));
  EXPECT_EQ(t.ants, 40);
  EXPECT_EQ(t.iterations, 100);
  EXPECT_EQ(t.alpha, 1.0);
  EXPECT_EQ(t.beta, 0.0);
  EXPECT_EQ(t.rho, 0.5);
  EXPECT_EQ(t.elitism, 0);
  EXPECT_EQ(t.dead_end, DeadEnd::drop);
  EXPECT_EQ(preset("default"), Params{});
  EXPECT_THROW(preset("fast"), InvalidArgument);
}

TEST(Params, SetByNameWithTypesAndRanges) {
  Params p;
  set_param(p, "beta", 7LL);
  EXPECT_EQ(p.beta, 7.0);
  set_param(p, "rho", 0.25);
  EXPECT_EQ(p.rho, 0.25);
  set_param(p, "dead_end", std::string("drop"));
  EXPECT_EQ(p.dead_end, DeadEnd::drop);
  set_param_from_text(p, "pheromone", "mmas");
  EXPECT_EQ(p.pheromone, PheromoneModel::mmas);
  set_param_from_text(p, "ants", "12");
  EXPECT_EQ(p.ants, 12);
  set_param_from_text(p, "q0", "0.9");
  EXPECT_EQ(p.q0, 0.9);
  EXPECT_EQ(param_to_string(p, param_spec("dead_end")), "drop");
  EXPECT_EQ(param_to_string(p, param_spec("ants")), "12");
}

TEST(Params, BadValuesNameTheParameter) {
  EXPECT_EQ(error_of([] { Params p; set_param(p, "betta", 1LL); }).substr(0, 26), "unknown parameter 'betta' ");
  EXPECT_EQ(error_of([] { Params p; set_param(p, "ants", 0.5); }), "parameter 'ants' must be a whole number");
  EXPECT_EQ(error_of([] { Params p; set_param(p, "ants", 0LL); }), "parameter 'ants' = 0 is out of range [1, 1e+06]");
  EXPECT_EQ(error_of([] { Params p; set_param(p, "beta", std::nan("")); }), "parameter 'beta' must be a finite number");
  EXPECT_EQ(error_of([] { Params p; set_param(p, "beta", HUGE_VAL); }), "parameter 'beta' must be a finite number");
  EXPECT_EQ(error_of([] { Params p; set_param(p, "dead_end", std::string("die")); }),
            "parameter 'dead_end' must be one of: drop, backtrack, share (got 'die')");
  EXPECT_EQ(error_of([] { Params p; set_param_from_text(p, "rho", "half"); }),
            "parameter 'rho' must be a finite number, got 'half'");
  EXPECT_EQ(error_of([] { Params p; set_param_from_text(p, "iterations", "-3"); }),
            "parameter 'iterations' = -3 is out of range [1, 1e+07]");
}

TEST(Params, ValidateChecksRangesNaNAndCrossRules) {
  EXPECT_EQ(error_of([] { Params p; p.rho = 1.5; validate(p); }), "parameter 'rho' = 1.5 is out of range [0, 1]");
  EXPECT_EQ(error_of([] { Params p; p.q0 = std::nan(""); validate(p); }).substr(0, 18), "parameter 'q0' = n");
  EXPECT_EQ(error_of([] { Params p; p.C = 0; validate(p); }), "parameter 'C' = 0 is out of range (0, 1e+12]");
  EXPECT_EQ(error_of([] { Params p; p.iterations = 0; validate(p); }),
            "parameter 'iterations' = 0 is out of range [1, 1e+07]");
  EXPECT_EQ(error_of([] { Params p; p.tau_min = 2; p.tau_max = 1; validate(p); }),
            "parameter 'tau_min' = 2 is above 'tau_max' = 1");
  EXPECT_EQ(error_of([] { Params p; p.elitism = 40; validate(p); }),
            "parameter 'elitism' = 40 must be smaller than 'population' = 20");
}

TEST(Params, ParseParamGivesTheTypedValueOfText) {
  EXPECT_EQ(parse_param("ants", "12"), ParamValue(12LL));
  EXPECT_EQ(parse_param("beta", "2"), ParamValue(2.0));  // a real, even written as a whole number
  EXPECT_EQ(parse_param("q0", "0.25"), ParamValue(0.25));
  EXPECT_EQ(parse_param("pheromone", "mmas"), ParamValue(std::string("mmas")));
  // Each value is checked against its own range; rules between parameters are validate()'s.
  EXPECT_EQ(parse_param("elitism", "100"), ParamValue(100LL));
  EXPECT_EQ(error_of([] { parse_param("rho", "1.5"); }), "parameter 'rho' = 1.5 is out of range [0, 1]");
  EXPECT_EQ(error_of([] { parse_param("C", "0"); }), "parameter 'C' = 0 is out of range (0, 1e+12]");
  EXPECT_EQ(error_of([] { parse_param("ants", "0"); }), "parameter 'ants' = 0 is out of range [1, 1e+06]");
  EXPECT_EQ(error_of([] { parse_param("ants", "1e3"); }), "parameter 'ants' must be a whole number, got '1e3'");
  EXPECT_EQ(error_of([] { parse_param("dead_end", "die"); }),
            "parameter 'dead_end' must be one of: drop, backtrack, share (got 'die')");
  EXPECT_EQ(error_of([] { parse_param("betta", "1"); }).substr(0, 26), "unknown parameter 'betta' ");
}

TEST(Params, ParamValueHasTheKindsType) {
  const Params p = preset("thesis");
  EXPECT_EQ(param_value(p, param_spec("iterations")), ParamValue(100LL));
  EXPECT_EQ(param_value(p, param_spec("beta")), ParamValue(0.0));
  EXPECT_EQ(param_value(p, param_spec("dead_end")), ParamValue(std::string("drop")));
}
