// The planners' parameters: one struct with defaults, and one table that names every field
// with its range, kind and meaning. Validation, the Python keyword arguments and the CLI's
// --param all go through the table, so no name is spelled twice.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "acoga/detail/text.hpp"
#include "acoga/error.hpp"

namespace acoga {

enum class DeadEnd : std::uint8_t { drop, backtrack, share };
enum class PheromoneModel : std::uint8_t { acs, as, mmas };
enum class Reinforce : std::uint8_t { iteration_best, best_so_far };
enum class Switch : std::uint8_t { off, on };
enum class LocalUpdate : std::uint8_t { step, iteration };
enum class GaSeeding : std::uint8_t { split, each };
enum class GaInit : std::uint8_t { walk, colony };
enum class TautOn : std::uint8_t { off, best, all };
enum class Corridor : std::uint8_t { off, colony, hpa };
enum class CorridorHandoff : std::uint8_t { best, pheromone };
enum class CorridorEta : std::uint8_t { through, goal };
enum class CorridorScore : std::uint8_t { abstract, grid };

// Defaults are the library's documented choices (docs/parameters.md); the thesis preset
// overrides the values the thesis prints.
struct Params {
  int ants = 20;
  int iterations = 100;
  double alpha = 1.0;
  double beta = 5.0;
  double rho = 0.5;
  double global_rate = 0.5;
  double q0 = 0.9;
  double C = 1.0;
  double Q = 1.0;
  double tau0 = 0.0;     // 0: automatic, 0.1 / lower bound of the path length
  double tau_min = 0.0;  // 0: automatic, tau_max / 1000
  double tau_max = 0.0;  // 0: automatic, Q / (rho * lower bound of the path length)
  double crossover_rate = 0.8;
  double mutation_rate = 0.5;
  int population = 20;
  int generations = 8;
  int elitism = 1;
  int max_steps = 0;  // 0: no limit
  double walk_limit = 6;  // times the best path's moves; 0: no limit
  DeadEnd dead_end = DeadEnd::share;
  PheromoneModel pheromone = PheromoneModel::acs;
  Reinforce reinforce = Reinforce::iteration_best;
  Switch shortcut = Switch::on;
  LocalUpdate local_update = LocalUpdate::step;
  GaSeeding ga_seeding = GaSeeding::split;
  GaInit ga_init = GaInit::colony;
  TautOn taut = TautOn::best;
  int taut_window = 16;  // cells a side; 0: string pulling only
  int relay = 256;        // moves a leg spans; 0: off
  int relay_ants = 10;
  int relay_stall = 3;
  int relay_passes = 8;
  double time_limit = 0;  // seconds; 0: none
  int stall = 10;         // iterations without a better path; 0: none
  int sa_moves = 20;
  double sa_temperature = 2.0;  // cells of length
  double sa_cooling = 0.95;
  Corridor corridor = Corridor::colony;
  int cluster = 16;  // cells a side
  int corridor_iterations = 50;
  int corridor_stall = 10;
  int corridor_routes = 1;
  int corridor_band = 2;  // clusters; 0: no fence
  CorridorHandoff corridor_handoff = CorridorHandoff::best;
  CorridorEta corridor_eta = CorridorEta::through;
  CorridorScore corridor_score = CorridorScore::grid;

  bool operator==(const Params& o) const;
};

using ParamValue = std::variant<long long, double, std::string>;

struct ParamSpec {
  enum class Kind { integer, real, choice };
  std::string_view name;
  Kind kind;
  double min, max;      // inclusive bounds for numbers
  bool min_exclusive;   // (min, max] instead of [min, max]
  std::array<std::string_view, 3> choices;  // for Kind::choice; unused entries empty
  std::string_view doc;
  double (*get)(const Params&);             // a choice reads as its index
  void (*set)(Params&, double);

  int choice_count() const noexcept {
    int n = 0;
    for (auto c : choices) n += !c.empty();
    return n;
  }
};

namespace detail {

template <auto Field>
double get_field(const Params& p) {
  return static_cast<double>(p.*Field);
}

template <auto Field>
void set_field(Params& p, double v) {
  using T = std::remove_reference_t<decltype(p.*Field)>;
  if constexpr (std::is_floating_point_v<T>)
    p.*Field = v;
  else
    p.*Field = static_cast<T>(static_cast<long long>(v));
}

template <auto Field>
constexpr ParamSpec integer(std::string_view name, double min, double max, std::string_view doc) {
  return {name, ParamSpec::Kind::integer, min, max, false, {}, doc, &get_field<Field>, &set_field<Field>};
}

template <auto Field>
constexpr ParamSpec real(std::string_view name, double min, double max, bool min_exclusive, std::string_view doc) {
  return {name, ParamSpec::Kind::real, min, max, min_exclusive, {}, doc, &get_field<Field>, &set_field<Field>};
}

template <auto Field>
constexpr ParamSpec choice(std::string_view name, std::array<std::string_view, 3> choices, std::string_view doc) {
  int n = 0;
  for (auto c : choices) n += !c.empty();
  return {name, ParamSpec::Kind::choice, 0, double(n - 1), false, choices, doc, &get_field<Field>, &set_field<Field>};
}

}  // namespace detail

inline const std::vector<ParamSpec>& param_specs() {
  using detail::choice;
  using detail::integer;
  using detail::real;
  static const std::vector<ParamSpec> specs = {
      integer<&Params::ants>("ants", 1, 1e6, "number of ants m per iteration"),
      integer<&Params::iterations>("iterations", 1, 1e7,
                                   "iterations of the main loop (generations for the GA; the ACA phase of GA-ACA; SA's rows)"),
      real<&Params::alpha>("alpha", 0, 20, false, "weight of the pheromone, tau^alpha (thesis eq. 3)"),
      real<&Params::beta>("beta", 0, 50, false, "weight of the heuristic, eta^beta (thesis eq. 3)"),
      real<&Params::rho>("rho", 0, 1, false,
                         "evaporation rate: local update (thesis eq. 6); AS and MMAS evaporate every move by it"),
      real<&Params::global_rate>("global_rate", 0, 1, false,
                                 "ACS global update rate, the alpha of thesis eq. 7 (a different alpha from eq. 3's)"),
      real<&Params::q0>("q0", 0, 1, false, "probability of exploitation in the pseudo-random-proportional rule (eq. 4)"),
      real<&Params::C>("C", 0, 1e12, true, "heuristic constant, eta = C / d_jn (eq. 5)"),
      real<&Params::Q>("Q", 0, 1e12, true, "pheromone deposit constant: a path of length L deposits Q / L"),
      real<&Params::tau0>("tau0", 0, 1e12, false,
                          "initial pheromone and the local update's target; 0 = automatic: 0.1 / octile distance start-goal"),
      real<&Params::tau_min>("tau_min", 0, 1e12, false, "lower pheromone bound; 0 = automatic: tau_max / 1000"),
      real<&Params::tau_max>("tau_max", 0, 1e12, false,
                             "upper pheromone bound; 0 = automatic: Q / (rho * octile distance start-goal)"),
      real<&Params::crossover_rate>("crossover_rate", 0, 1, false, "crossover probability Pc (GA; ACA-GA's crossover)"),
      real<&Params::mutation_rate>("mutation_rate", 0, 1, false, "mutation probability Pm per individual (GA)"),
      integer<&Params::population>("population", 2, 1e6, "GA population size"),
      integer<&Params::generations>("generations", 0, 1e7, "generations of GA-ACA's GA phase"),
      integer<&Params::elitism>("elitism", 0, 1e6, "GA: best individuals copied unchanged into the next generation"),
      integer<&Params::max_steps>("max_steps", 0, 1e9,
                                  "steps an ant may take in one iteration before it is dropped; 0 = no limit"),
      real<&Params::walk_limit>("walk_limit", 0, 1e6, false,
                                "an ant still walking after this many times the best path's moves so far is "
                                "dropped (beyond the thesis); 0 = no limit"),
      choice<&Params::dead_end>("dead_end", {"drop", "backtrack", "share"},
                                "an ant with no legal move: drop it (textbook), step back and go on, or step back "
                                "and close the cell it left to the colony's other ants for the iteration"),
      choice<&Params::pheromone>("pheromone", {"acs", "as", "mmas"},
                                 "update model: acs (thesis: local + global on the best path), as (Ant System), "
                                 "mmas (MAX-MIN Ant System)"),
      choice<&Params::reinforce>("reinforce", {"iteration_best", "best_so_far", ""},
                                 "which path the global update reinforces (acs, mmas)"),
      choice<&Params::shortcut>("shortcut", {"off", "on", ""},
                                "cut out the cells between two cells of a path that are one legal move apart, on "
                                "every ant's path and GA individual (beyond the thesis)"),
      choice<&Params::local_update>("local_update", {"step", "iteration", ""},
                                    "when ACS's local update (eq. 6) applies: after every synchronous step to the "
                                    "moves just made (thesis step 4), or once an iteration to each move made in it"),
      choice<&Params::ga_seeding>("ga_seeding", {"split", "each", ""},
                                  "GA-ACA's initial pheromone from the GA's k distinct final paths: split Q/L among "
                                  "them (Q/(kL) each) or lay Q/L on each"),
      choice<&Params::ga_init>("ga_init", {"walk", "colony", ""},
                               "the GA's initial population (GA, GA-ACA) and SA's first path: uniform random walks (thesis) or the "
                               "walks of a colony's ants on untouched pheromone, guided by the heuristic (beyond "
                               "the thesis)"),
      choice<&Params::taut>("taut", {"off", "best", "all"},
                            "string pulling (beyond the thesis): straight octile segments replace stretches of a "
                            "path where every move is legal and the path gets shorter; on each iteration's best "
                            "path, or on every ant's path and GA individual"),
      integer<&Params::taut_window>("taut_window", 0, 16,
                                    "with taut: after string pulling, each stretch of the path that fits in a "
                                    "window this many cells a side is replaced by a shortest path within the "
                                    "window (windows overlap by half); 0 or 1 = string pulling only"),
      integer<&Params::relay>("relay", 0, 1e6,
                              "the colonies' new best paths: legs of this many moves (overlapping by half) "
                              "planned again, each by a colony of its own, and spliced in where shorter (beyond "
                              "the thesis); 0 = off"),
      integer<&Params::relay_ants>("relay_ants", 1, 1e6, "with relay: the ants of a leg's colony"),
      integer<&Params::relay_stall>("relay_stall", 0, 1e7,
                                    "with relay: a leg's colony stops after this many iterations without a "
                                    "shorter path (0 = never: it runs `iterations`)"),
      integer<&Params::relay_passes>("relay_passes", 1, 1000,
                                     "with relay: passes over the path at most, each after one that shortened "
                                     "it by 1 % or more, its legs shifted by a quarter span"),
      real<&Params::time_limit>("time_limit", 0, 1e9, false,
                                "stop after this many seconds of wall time, at the end of an iteration; 0 = no "
                                "limit (a run so bounded depends on the machine, not on its seed alone)"),
      integer<&Params::stall>("stall", 0, 1e7,
                              "stop after this many iterations of a phase without a shorter path (GA-ACA's colony "
                              "phase counts on from its GA phase, and runs one iteration at least); 0 = never"),
      integer<&Params::sa_moves>("sa_moves", 1, 1e6, "SA: neighbours of the current path proposed in each history row"),
      real<&Params::sa_temperature>("sa_temperature", 0, 1e6, false,
                                    "SA: the first row's temperature T, in cells of length: a neighbour longer by d "
                                    "than the current path is accepted with probability exp(-d / T); 0 = never"),
      real<&Params::sa_cooling>("sa_cooling", 0, 1, true,
                                "SA: the temperature's factor from one row to the next (geometric cooling)"),
      choice<&Params::corridor>("corridor", {"off", "colony", "hpa"},
                                "a first corridor chosen on the map's cluster abstraction (HPA*'s clusters "
                                "and entrances) and refined on the grid before the planner's search runs: the "
                                "colonies' best to beat, the GA's first individual, SA's first path; chosen by "
                                "an ant colony on the abstract graph, or, as an exact-side yardstick, by A* on "
                                "it (HPA*); off = none (beyond the thesis; off in the thesis and plain presets)"),
      integer<&Params::cluster>("cluster", 2, 16,
                                "with corridor: the abstraction's clusters, this many cells a side (exact "
                                "searches stay within one cluster)"),
      integer<&Params::corridor_iterations>("corridor_iterations", 1, 1e7,
                                            "with corridor = colony: iterations of the colony on the abstract "
                                            "graph (its ants are `ants`)"),
      integer<&Params::corridor_stall>("corridor_stall", 0, 1e7,
                                       "with corridor = colony: it stops after this many iterations without "
                                       "a shorter route; 0 = never"),
      integer<&Params::corridor_routes>("corridor_routes", 1, 64,
                                        "with corridor = colony: the abstract colony keeps the shortest route of "
                                        "each of this many corridors (two routes are one corridor when more than "
                                        "half the clusters of the one crossing fewer are the other's too); each is "
                                        "refined on the grid and improved, the colonies take the shortest, the GA "
                                        "all of them as first individuals; 1 = the colony's best route alone"),
      integer<&Params::corridor_band>("corridor_band", 0, 64,
                                      "with corridor, ACA and ACA-GA: the grid colony's ants walk only in the "
                                      "clusters the corridor's refined paths cross and the band - 1 rings of "
                                      "clusters around them (1 = those clusters alone); 0 = anywhere"),
      choice<&Params::corridor_handoff>("corridor_handoff", {"best", "pheromone", ""},
                                        "with corridor, ACA and ACA-GA: the refined corridor path is the grid "
                                        "colony's best path to beat (best), and also reinforced on its field as "
                                        "the global update would (pheromone)"),
      choice<&Params::corridor_score>("corridor_score", {"abstract", "grid", ""},
                                      "with corridor = colony: what an iteration's best route is worth to the "
                                      "abstract colony, its length on the abstract graph, or its length once "
                                      "refined on the grid and repaired (taut window, relay), which its global "
                                      "update then deposits by (each distinct route repaired once)"),
      choice<&Params::corridor_eta>("corridor_eta", {"through", "goal", ""},
                                    "with corridor = colony: the abstract colony's heuristic, eta = C / (edge "
                                    "length + distance from the edge's end to the goal), or C / distance to the "
                                    "goal as the grid colony's (eq. 5); to the beta either way"),
  };
  return specs;
}

inline std::string param_names() {
  std::string names;
  for (const auto& s : param_specs()) {
    if (!names.empty()) names += ", ";
    names += s.name;
  }
  return names;
}

inline const ParamSpec& param_spec(std::string_view name) {
  for (const auto& s : param_specs())
    if (s.name == name) return s;
  throw InvalidArgument("unknown parameter '" + std::string(name) + "' (known: " + param_names() + ", preset)");
}

inline bool Params::operator==(const Params& o) const {
  for (const auto& s : param_specs())
    if (s.get(*this) != s.get(o)) return false;
  return true;
}

// The value of a parameter as text: a number, or a choice's name.
inline std::string param_to_string(const Params& p, const ParamSpec& s) {
  const double v = s.get(p);
  if (s.kind == ParamSpec::Kind::choice) return std::string(s.choices[static_cast<std::size_t>(v)]);
  if (s.kind == ParamSpec::Kind::integer) return std::to_string(static_cast<long long>(v));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The value of a parameter with its kind's type: a whole number, a real, or a choice's name.
inline ParamValue param_value(const Params& p, const ParamSpec& s) {
  const double v = s.get(p);
  switch (s.kind) {
    case ParamSpec::Kind::choice: return std::string(s.choices[static_cast<std::size_t>(v)]);
    case ParamSpec::Kind::integer: return static_cast<long long>(v);
    case ParamSpec::Kind::real: break;
  }
  return v;
}

// One value inside its range.
inline void check_range(const Params& p, const ParamSpec& s) {
  if (s.kind == ParamSpec::Kind::choice) return;  // set only through the table
  const double v = s.get(p);
  const bool low_ok = s.min_exclusive ? v > s.min : v >= s.min;
  if (std::isnan(v) || !low_ok || v > s.max)
    throw InvalidArgument("parameter '" + std::string(s.name) + "' = " + param_to_string(p, s) +
                          " is out of range " + (s.min_exclusive ? "(" : "[") + detail::format_number(s.min) +
                          ", " + detail::format_number(s.max) + "]");
}

// Each value inside its range, and the few rules that tie two parameters together.
inline void validate(const Params& p) {
  for (const auto& s : param_specs()) check_range(p, s);
  if (p.tau_min > 0 && p.tau_max > 0 && p.tau_min > p.tau_max)
    throw InvalidArgument("parameter 'tau_min' = " + detail::format_number(p.tau_min) +
                          " is above 'tau_max' = " + detail::format_number(p.tau_max));
  if (p.elitism >= p.population)
    throw InvalidArgument("parameter 'elitism' = " + std::to_string(p.elitism) +
                          " must be smaller than 'population' = " + std::to_string(p.population));
}

inline void set_param(Params& p, std::string_view name, const ParamValue& value) {
  const ParamSpec& s = param_spec(name);
  const std::string n(name);
  switch (s.kind) {
    case ParamSpec::Kind::choice: {
      const auto* text = std::get_if<std::string>(&value);
      std::string options;
      for (int i = 0; i < s.choice_count(); ++i) {
        if (text && s.choices[static_cast<std::size_t>(i)] == *text) return s.set(p, i);
        options += (i ? ", " : "") + std::string(s.choices[static_cast<std::size_t>(i)]);
      }
      throw InvalidArgument("parameter '" + n + "' must be one of: " + options +
                            (text ? " (got '" + *text + "')" : " (got a number)"));
    }
    case ParamSpec::Kind::integer:
      if (const auto* i = std::get_if<long long>(&value)) {
        if (*i < s.min || *i > s.max)
          throw InvalidArgument("parameter '" + n + "' = " + std::to_string(*i) + " is out of range [" +
                                detail::format_number(s.min) + ", " + detail::format_number(s.max) + "]");
        return s.set(p, double(*i));
      }
      throw InvalidArgument("parameter '" + n + "' must be a whole number");
    case ParamSpec::Kind::real:
      if (const auto* i = std::get_if<long long>(&value)) return s.set(p, double(*i));
      if (const auto* d = std::get_if<double>(&value)) {
        if (!std::isfinite(*d)) throw InvalidArgument("parameter '" + n + "' must be a finite number");
        return s.set(p, *d);
      }
      throw InvalidArgument("parameter '" + n + "' must be a number");
  }
}

// From command-line text: "7", "0.25", "backtrack".
inline void set_param_from_text(Params& p, std::string_view name, std::string_view text) {
  const ParamSpec& s = param_spec(name);
  if (s.kind == ParamSpec::Kind::choice) return set_param(p, name, std::string(text));
  if (s.kind == ParamSpec::Kind::integer) {
    const bool negative = !text.empty() && text.front() == '-';
    const auto v = detail::parse_count(negative ? text.substr(1) : text);
    if (!v) throw InvalidArgument("parameter '" + std::string(name) + "' must be a whole number, got '" + std::string(text) + "'");
    return set_param(p, name, negative ? -*v : *v);
  }
  const auto v = detail::parse_real(text);
  if (!v) throw InvalidArgument("parameter '" + std::string(name) + "' must be a finite number, got '" + std::string(text) + "'");
  set_param(p, name, *v);
}

// The value command-line text gives one parameter, checked against that parameter's range
// (the rules between parameters need a whole set: validate()).
inline ParamValue parse_param(std::string_view name, std::string_view text) {
  Params p;
  set_param_from_text(p, name, text);
  const ParamSpec& s = param_spec(name);
  check_range(p, s);
  return param_value(p, s);
}

// The presets, said once: what each sets and what it is for. acoga params, acoga plan --help,
// plan's docstring and the docs print this table; every list of presets derives from it.
struct PresetInfo {
  std::string_view name;
  std::string_view adds;     // what it sets, beside the thesis's values
  std::string_view purpose;  // when to use it
};

inline constexpr std::array<PresetInfo, 3> preset_table = {{
    {"default",
     "the library's documented values: the heuristic (beta 5), dead ends shared, the walk limit, a GA "
     "seeded by a colony's walks, stall 10, the improvement steps (shortcut, taut window, relay), and "
     "the corridor: a route chosen by an ant colony on the map's cluster abstraction, the colonies' "
     "ants kept to the clusters it crosses and those next to them",
     "short paths on large maps; the corridor and the improvement steps do most of the work there"},
    {"thesis",
     "the values chapter 5.3 prints (40 ants, 100 iterations, beta 0, ants dropped in dead ends, no "
     "elitism) and nothing beyond the thesis",
     "reproducing the thesis on its 10 x 10 maps; on large maps ACA and ACA-GA rarely arrive"},
    {"plain",
     "the thesis's values plus only what makes the planners arrive on real maps: beta 5, dead-end "
     "backtracking, the walk limit 6; no shortcut, taut window, relay or corridor",
     "comparing the algorithms themselves on real maps"},
}};

inline constexpr std::array<std::string_view, preset_table.size()> preset_names = [] {
  std::array<std::string_view, preset_table.size()> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = preset_table[i].name;
  return names;
}();

inline std::string preset_list() {
  std::string names;
  for (auto n : preset_names) names += (names.empty() ? "" : ", ") + std::string(n);
  return names;
}

// "default": the library's documented choices. "thesis": the values chapter 5.3 prints (m = 40,
// 100 iterations, alpha = 1, beta = 0, rho = 0.5), the global update of eq. 7 with its alpha = 1
// on the iteration's best (eq. 8), ants dropped in dead ends, no elitism; what the thesis leaves
// open keeps the library's default. "plain": the thesis's, with the three settings without which
// its ants rarely reach the goal of a large map, and none that shortens a path once found.
inline Params preset(std::string_view name) {
  Params p;
  if (name == "default") return p;
  if (name == "thesis" || name == "plain") {
    const Params defaults;
    p.beta = 0.0;
    p.global_rate = 1.0;
    p.reinforce = Reinforce::iteration_best;
    p.dead_end = DeadEnd::drop;
    p.elitism = 0;
    p.shortcut = Switch::off;
    // Beyond the thesis, all off: what the defaults change for large maps.
    p.ants = 40;
    p.q0 = 0.5;
    p.walk_limit = 0;
    p.ga_init = GaInit::walk;
    p.taut = TautOn::off;
    p.taut_window = 0;
    p.relay = 0;
    p.stall = 0;
    p.population = 40;
    p.generations = 20;
    p.corridor = Corridor::off;
    if (name == "plain") {
      p.beta = defaults.beta;
      p.dead_end = DeadEnd::backtrack;
      p.walk_limit = defaults.walk_limit;
    }
    return p;
  }
  throw InvalidArgument("unknown preset '" + std::string(name) + "' (known: " + preset_list() + ")");
}

}  // namespace acoga
