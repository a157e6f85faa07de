// acoga-bench's argument parsing and case selection (bench/options.hpp, bench/cases.hpp).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cases.hpp"
#include "options.hpp"
#include "test_support.hpp"

using namespace acoga;
using namespace acoga::bench;

namespace {
using Args = std::vector<std::string>;

const std::string map04 = test::repo_path("maps/map04.map");

Args with_map(Args more) {
  Args a{"--map", map04, "--start", "1", "--goal", "100"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// The message parse_options fails with ("" when it does not fail).
std::string error_of(const Args& args) {
  return test::refusal_of([&] { parse_options(args); });
}

io::Scenario scenario(long long bucket) {
  io::Scenario s;
  s.bucket = bucket;
  s.map_width = s.map_height = 10;
  return s;
}
}  // namespace

TEST(BenchOptions, DefaultsAndEveryOption) {
  const Options d = parse_options(with_map({}));
  EXPECT_EQ(d.action, Action::run);
  EXPECT_EQ(d.algorithms, std::vector<std::string>{"aca-ga"});
  EXPECT_EQ(d.runs, 10);
  EXPECT_EQ(d.threads, 0);
  EXPECT_EQ(d.seed, 0u);
  EXPECT_EQ(d.rule, default_diagonal_rule);
  EXPECT_EQ(d.format, "jsonl");
  EXPECT_EQ(d.progress, -1);
  EXPECT_FALSE(d.history);
  EXPECT_FALSE(d.path);

  const Options o = parse_options(with_map({"--algorithm", "ga,astar", "--runs", "7", "--seed", "12", "--threads", "2",
                                            "--diagonal", "always", "--preset", "thesis", "--param", "beta=7",
                                            "--param", "dead_end=backtrack", "--format", "csv", "--output", "x.csv",
                                            "--history", "--path", "--no-progress"}));
  EXPECT_EQ(o.algorithms, (std::vector<std::string>{"ga", "astar"}));
  EXPECT_EQ(o.runs, 7);
  EXPECT_EQ(o.seed, 12u);
  EXPECT_EQ(o.threads, 2);
  EXPECT_EQ(o.rule, DiagonalRule::always);
  EXPECT_EQ(o.format, "csv");
  EXPECT_EQ(o.output, "x.csv");
  EXPECT_TRUE(o.history);
  EXPECT_TRUE(o.path);
  EXPECT_EQ(o.progress, 0);
  const Params p = params_of(o);
  EXPECT_EQ(p.beta, 7.0);                   // --param over the preset
  EXPECT_EQ(p.dead_end, DeadEnd::backtrack);
  EXPECT_EQ(p.reinforce, Reinforce::iteration_best);  // the thesis preset otherwise
  EXPECT_EQ(parse_options(with_map({"--progress"})).progress, 1);
}

TEST(BenchOptions, AllStandsForEveryPlannerOfTheRegistry) {
  std::vector<std::string> every;
  for (const AlgorithmSpec& s : registry()) every.emplace_back(s.name);
  EXPECT_EQ(parse_options(with_map({"--algorithm", "all"})).algorithms, every);
  EXPECT_EQ(parse_options(with_map({"--algorithm", "astar,all"})).algorithms.size(), every.size() + 1);
  EXPECT_GE(every.size(), 5u);
}

TEST(BenchOptions, HelpAndListParamsAreActionsNotExits) {
  EXPECT_EQ(parse_options(Args{"--help"}).action, Action::help);
  EXPECT_EQ(parse_options(Args{"-h", "--bogus"}).action, Action::help);  // before anything else is checked
  EXPECT_EQ(parse_options(Args{"--list-params"}).action, Action::list_params);
  std::ostringstream out;
  list_params(out);
  for (const auto& s : param_specs()) EXPECT_NE(out.str().find(std::string(s.name) + "  (default"), std::string::npos);
}

TEST(BenchOptions, ScenarioSelectionOptions) {
  const Options o = parse_options(
      Args{"--map", map04, "--scen", "x.scen", "--scenarios", "0:100:5", "--bucket", "1,3:6", "--per-bucket", "2"});
  EXPECT_EQ(o.scen, "x.scen");
  EXPECT_EQ(o.scenarios, "0:100:5");
  EXPECT_EQ(o.buckets, "1,3:6");
  EXPECT_EQ(o.per_bucket, 2);
}

TEST(BenchOptions, BadInputIsOneClearLine) {
  const std::vector<std::pair<Args, std::string>> cases = {
      {{}, "--map is required"},
      {{"--map", map04}, "give either --scen or both --start and --goal"},
      {{"--map", map04, "--start", "1"}, "give either --scen or both --start and --goal"},
      {{"--map", map04, "--scen", "a.scen", "--start", "1", "--goal", "2"}, "not both"},
      {{"--map", map04, "--start", "1", "--goal", "2", "--bucket", "3"}, "need --scen"},
      {{"--bogus"}, "unknown option '--bogus'"},
      {with_map({"--runs"}), "option --runs needs a value"},
      {with_map({"--runs", "0"}), "--runs must be between 1 and 1000000"},
      {with_map({"--runs", "2000000"}), "--runs must be between 1 and 1000000"},
      {with_map({"--runs", "ten"}), "--runs 'ten' is not a non-negative whole number"},
      {with_map({"--runs", "-3"}), "is not a non-negative whole number"},
      {with_map({"--seed", "1.5"}), "--seed '1.5'"},
      {with_map({"--threads", "5000"}), "--threads must be at most 1024"},
      {with_map({"--format", "xml"}), "unknown format 'xml'"},
      {with_map({"--algorithm", "pso"}), "unknown algorithm 'pso'"},
      {with_map({"--algorithm", "aca,"}), "unknown algorithm ''"},
      {with_map({"--diagonal", "sometimes"}), "unknown diagonal rule 'sometimes'"},
      {with_map({"--preset", "fast"}), "unknown preset 'fast'"},
      {with_map({"--param", "betta=1"}), "unknown parameter 'betta'"},
      {with_map({"--param", "beta"}), "--param takes NAME=VALUE"},
      {with_map({"--param", "=3"}), "--param takes NAME=VALUE"},
      {with_map({"--param", "rho=2"}), "parameter 'rho' = 2 is out of range [0, 1]"},
      {with_map({"--param", "ants=many"}), "parameter 'ants' must be a whole number"},
      {with_map({"--param", "ants=2.5"}), "parameter 'ants' must be a whole number"},
      {with_map({"--param", "beta=nan"}), "parameter 'beta' must be a finite number"},
      {with_map({"--param", "dead_end=stop"}), "parameter 'dead_end' must be one of: drop, backtrack"},
      {with_map({"--param", "elitism=40"}), "must be smaller than 'population'"},
      {{"--map", map04, "--scen", "a.scen", "--scenarios", "7"}, "--scenarios takes A:B or A:B:S"},
      {{"--map", map04, "--scen", "a.scen", "--scenarios", "9:3"}, "--scenarios 9:3 is empty"},
      {{"--map", map04, "--scen", "a.scen", "--scenarios", "0:9:0"}, "--scenarios step must be at least 1"},
      {{"--map", map04, "--scen", "a.scen", "--scenarios", "a:b"}, "--scenarios start 'a'"},
      {{"--map", map04, "--scen", "a.scen", "--bucket", "1,x"}, "--bucket 'x'"},
      {{"--map", map04, "--scen", "a.scen", "--per-bucket", "-1"}, "--per-bucket '-1'"},
      {{"--map", map04, "--start", "1", "--goal", "100", "--skip-per-bucket", "2"}, "need --scen"},
  };
  for (const auto& [args, expected] : cases) {
    const std::string e = error_of(args);
    EXPECT_NE(e.find(expected), std::string::npos) << "got: '" << e << "' expected: '" << expected << "'";
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(BenchOptions, RangesAndLists) {
  const Range r = parse_range("2:10:3", 100, "x");
  EXPECT_TRUE(r.contains(2) && r.contains(5) && r.contains(8));
  EXPECT_FALSE(r.contains(3) || r.contains(11) || r.contains(1));
  const Range open = parse_range(":", 7, "x");
  EXPECT_EQ(open.first, 0);
  EXPECT_EQ(open.last, 7);
  EXPECT_EQ(parse_range("4:", 7, "x").last, 7);
  const auto list = parse_list("1,4:6", 100, "x");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_TRUE(list[0].contains(1) && !list[0].contains(2));
  EXPECT_TRUE(list[1].contains(4) && list[1].contains(5) && !list[1].contains(6));
}

TEST(BenchCases, SelectionByRangeBucketAndPerBucket) {
  std::vector<io::Scenario> scen;
  for (long long b = 0; b < 5; ++b)
    for (int k = 0; k < 4; ++k) scen.push_back(scenario(b));  // 20 scenarios, buckets 0..4, 4 each
  Options o;
  o.scen = "x.scen";
  EXPECT_EQ(select_scenarios(scen, o).size(), 20u);
  o.scenarios = "0:20:4";
  EXPECT_EQ(select_scenarios(scen, o), (std::vector<std::size_t>{0, 4, 8, 12, 16}));  // one of each bucket
  o.scenarios = "";
  o.buckets = "1,3:";
  o.per_bucket = 2;
  EXPECT_EQ(select_scenarios(scen, o), (std::vector<std::size_t>{4, 5, 12, 13, 16, 17}));
  o.skip_per_bucket = 2;  // the scenarios next to those: held out from a protocol tuned on them
  EXPECT_EQ(select_scenarios(scen, o), (std::vector<std::size_t>{6, 7, 14, 15, 18, 19}));
  o.skip_per_bucket = 3;
  EXPECT_EQ(select_scenarios(scen, o), (std::vector<std::size_t>{7, 15, 19}));
  o.skip_per_bucket = 0;
  o.buckets = "9";
  EXPECT_NE(test::refusal_of([&] { select_scenarios(scen, o); }).find("no scenario of x.scen matches"),
            std::string::npos);
  o.buckets = "";
  o.scenarios = "10:21";
  EXPECT_NE(test::refusal_of([&] { select_scenarios(scen, o); }).find("not a range inside the file's 20 scenarios"),
            std::string::npos);
}

TEST(BenchCases, CellsFromSerialsAndXYAndScenarioFiles) {
  const Grid g = io::read_map(map04);
  EXPECT_EQ(parse_cell(g, "1", "start"), 0);
  EXPECT_EQ(parse_cell(g, "100", "goal"), 99);
  EXPECT_EQ(parse_cell(g, "3,2", "start"), g.index(3, 2));
  EXPECT_THROW(parse_cell(g, "0", "start"), InvalidArgument);
  EXPECT_THROW(parse_cell(g, "101", "start"), InvalidArgument);
  EXPECT_THROW(parse_cell(g, "10,0", "start"), InvalidArgument);
  EXPECT_THROW(parse_cell(g, "1,x", "start"), InvalidArgument);

  Options o = parse_options(with_map({}));
  const auto one = cases_of(o, g);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].start, 0);
  EXPECT_EQ(one[0].line, 0);
  o.start = "6,0";  // map04: (6, 0) is an obstacle
  EXPECT_NE(test::refusal_of([&] { cases_of(o, g); }).find("is an obstacle"), std::string::npos);

  const std::string dir = test::repo_path("maps/benchmarks/movingai/");
  const Grid arena = io::read_map(dir + "arena.map");
  Options s = parse_options(Args{"--map", dir + "arena.map", "--scen", dir + "arena.map.scen", "--bucket", "3",
                                 "--per-bucket", "2"});
  const auto cases = cases_of(s, arena);
  ASSERT_EQ(cases.size(), 2u);
  for (const Case& c : cases) {
    EXPECT_EQ(c.bucket, 3);
    EXPECT_GT(c.line, 1);
    EXPECT_EQ(c.index, c.line - 2);  // one version line, then one line a scenario
    ASSERT_TRUE(c.listed_optimum);
    EXPECT_NEAR(shortest_path(arena, c.start, c.goal).length, *c.listed_optimum, 1e-3);
  }
  s.scen = dir + "none.scen";
  EXPECT_THROW(cases_of(s, arena), FileNotFound);
  s.scen = dir + "arena.map.scen";  // a scenario file for another map size
  EXPECT_NE(test::refusal_of([&] { cases_of(s, g); }).find("is for a 49 x 49 map"), std::string::npos);
}
