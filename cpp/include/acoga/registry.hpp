// The planners, each said once: the one table (`registry()`) that names every planner and tells
// the rest of the code what it needs to know about it. Dispatch (planner.hpp), the memory check
// (memory.hpp), acoga-bench's help and `--algorithm all`, the bindings and, through them, the
// Python package's lists, colours, figures, campaigns and bench drivers all read it; no list of
// planner names is written anywhere else. docs/adding-a-planner.md says how to add one.
//
// Each planner is a type in algorithms/ with one interface,
//
//   void run(const Problem&, const Params&, Rng&, RunResult&, ops::PheromoneArray* final_pheromone) const;
//
// that runs from the seeded Rng, fills the result's path, length, history and counts, and, when
// `final_pheromone` is not null, leaves its final field there (a planner without one leaves it).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "acoga/algorithms/aca.hpp"
#include "acoga/algorithms/aca_ga.hpp"
#include "acoga/algorithms/ga.hpp"
#include "acoga/algorithms/ga_aca.hpp"
#include "acoga/algorithms/sa.hpp"
#include "acoga/error.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/params.hpp"
#include "acoga/problem.hpp"
#include "acoga/result.hpp"
#include "acoga/rng.hpp"

namespace acoga {

enum class Algorithm : std::uint8_t { ga, aca, ga_aca, aca_ga, sa };

// One phase of a planner's run, in the order it runs: the kind of history row it records
// (Phase::ga, rows of paths; Phase::aca, colony rows with a pheromone field), the parameter that
// bounds its rows, and for rows of paths the parameter that sizes them (empty: one path).
struct PhaseSpec {
  Phase kind = Phase::aca;
  std::string_view rows;   // a parameter's name: "iterations", "generations"
  std::string_view paths;  // Phase::ga rows: "population", or empty for one path
};

using RunAlgorithm = void (*)(const Problem&, const Params&, Rng&, RunResult&, ops::PheromoneArray*);

struct AlgorithmSpec {
  Algorithm id;
  std::string_view name;     // what plan(), --algorithm and the records call it
  std::string_view label;    // what tables and figures call it
  bool thesis;               // one of the thesis's four planners (its chapter 4)
  bool pheromone;            // keeps a pheromone field, which keep_pheromone hands back
  bool population;           // evolves a population of paths
  std::array<PhaseSpec, 2> phases;  // the first phase_count are used
  int phase_count;
  // The parameters it reads, in groups of space-separated names (tests/cpp/test_registry.cpp
  // checks that no other parameter changes its result).
  std::array<std::string_view, 5> params;
  std::string_view color;    // its colour in figures (a Matplotlib colour)
  std::string_view summary;  // one line, for --help and the docs
  RunAlgorithm run;
};

namespace detail {
template <class A>
void run_algorithm(const Problem& problem, const Params& p, Rng& rng, RunResult& r, ops::PheromoneArray* tau) {
  A{}.run(problem, p, rng, r, tau);
}

// The groups of parameters the planners share. Every planner reads the search's and, through
// the relay's leg colonies (and ga_init = colony), the colony's.
inline constexpr std::string_view search_params =
    "iterations stall time_limit shortcut taut taut_window relay relay_ants relay_stall relay_passes";
inline constexpr std::string_view colony_params =
    "ants alpha beta rho global_rate q0 C Q tau0 tau_min tau_max max_steps walk_limit dead_end pheromone "
    "reinforce local_update";
// The corridor phase (algorithms/corridor.hpp), which every planner has; how the path is handed
// over (corridor_handoff) only matters to a colony that runs after it.
inline constexpr std::string_view corridor_params = "corridor cluster corridor_iterations corridor_stall corridor_eta corridor_routes corridor_score";
inline constexpr std::string_view ga_params = "population crossover_rate mutation_rate elitism ga_init";
}  // namespace detail

inline const std::array<AlgorithmSpec, 5>& registry() {
  using detail::colony_params;
  using detail::corridor_params;
  using detail::ga_params;
  using detail::run_algorithm;
  using detail::search_params;
  static const std::array<AlgorithmSpec, 5> table = {{
      {Algorithm::ga, "ga", "GA", true, false, true,
       {{{Phase::ga, "iterations", "population"}}}, 1,
       {search_params, colony_params, ga_params, corridor_params, ""}, "tab:green",
       "genetic algorithm (thesis 4.1): roulette selection, crossover at a shared cell, mutation",
       &run_algorithm<algorithms::GeneticAlgorithm>},
      {Algorithm::aca, "aca", "ACA", true, true, false,
       {{{Phase::aca, "iterations", ""}}}, 1,
       {search_params, colony_params, corridor_params, "corridor_handoff corridor_band", ""}, "tab:blue",
       "ant colony algorithm (thesis 3.2): ACS transition rule, local and global pheromone updates",
       &run_algorithm<algorithms::AntColony<>>},
      {Algorithm::ga_aca, "ga-aca", "GA-ACA", true, true, true,
       {{{Phase::ga, "generations", "population"}, {Phase::aca, "iterations", ""}}}, 2,
       {search_params, colony_params, ga_params, "generations ga_seeding", corridor_params}, "tab:orange",
       "GA phase whose final population lays the colony's initial pheromone (thesis 4.2)",
       &run_algorithm<algorithms::GaAca>},
      {Algorithm::aca_ga, "aca-ga", "ACA-GA", true, true, false,
       {{{Phase::aca, "iterations", ""}}}, 1,
       {search_params, colony_params, "crossover_rate", corridor_params, "corridor_handoff corridor_band"}, "tab:red",
       "ant colony whose iteration's best is crossed with another ant's path (thesis 4.3)",
       &run_algorithm<algorithms::AcaGa>},
      {Algorithm::sa, "sa", "SA", false, false, false,
       {{{Phase::ga, "iterations", ""}}}, 1,
       {search_params, colony_params, "ga_init", "sa_moves sa_temperature sa_cooling", corridor_params}, "tab:purple",
       "simulated annealing on one path: mutation, insertion and deletion moves, Metropolis rule",
       &run_algorithm<algorithms::SimulatedAnnealing>},
  }};
  return table;
}

// Every planner, in the table's order.
inline const std::vector<Algorithm>& all_algorithms() {
  static const std::vector<Algorithm> all = [] {
    std::vector<Algorithm> v;
    for (const AlgorithmSpec& s : registry()) v.push_back(s.id);
    return v;
  }();
  return all;
}

inline const AlgorithmSpec& spec(Algorithm a) {
  for (const AlgorithmSpec& s : registry())
    if (s.id == a) return s;
  throw InvalidArgument("unknown algorithm " + std::to_string(static_cast<int>(a)));
}

inline std::string_view to_string(Algorithm a) noexcept {
  for (const AlgorithmSpec& s : registry())
    if (s.id == a) return s.name;
  return "?";
}

// Every planner's name, in the table's order, separated by `sep`.
inline std::string algorithm_names(std::string_view sep = ", ") {
  std::string out;
  for (const AlgorithmSpec& s : registry()) {
    if (!out.empty()) out += sep;
    out += s.name;
  }
  return out;
}

inline Algorithm parse_algorithm(std::string_view name) {
  for (const AlgorithmSpec& s : registry())
    if (s.name == name) return s.id;
  throw InvalidArgument("unknown algorithm '" + std::string(name) + "' (expected one of: " + algorithm_names() + ")");
}

// Whether `a` reads the parameter `name` (the table's groups).
inline bool reads_param(const AlgorithmSpec& a, std::string_view name) {
  for (std::string_view group : a.params)
    for (std::size_t i = 0; i < group.size();) {
      const std::size_t end = std::min(group.find(' ', i), group.size());
      if (group.substr(i, end - i) == name) return true;
      i = end + 1;
    }
  return false;
}

}  // namespace acoga
