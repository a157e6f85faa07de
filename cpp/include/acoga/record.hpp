// A run's record, declared once: its scalar fields (name, meaning, how to read it), its history
// columns, and the two measures computed from them (the gap to c*, the arrival rate).
// acoga-bench's records, the bindings' RunResult properties, acoga/_core.pyi and the Python
// Result's properties all follow from these tables (tools/gen_record.py writes the Python side).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "acoga/params.hpp"
#include "acoga/result.hpp"

namespace acoga {

// A field's value. Its alternative is the field's type: the seed, a count, a number (which may
// be infinite: length without a path, c* when unreachable; or NaN: cpu_seconds where not
// measured) or a name.
using FieldValue = std::variant<std::uint64_t, long long, double, std::string_view>;

// The Python type of each FieldValue alternative, in order.
inline constexpr std::array<std::string_view, 4> field_python_types{"int", "int", "float", "str"};

struct RecordField {
  std::string_view name;
  std::string_view doc;  // one sentence: the property's docstring, in C++ and in Python
  FieldValue (*get)(const RunResult&);
  bool timing = false;  // a measured time: two runs of one seed agree on every field but these
};

// The scalar fields in record order; every parameter, as param_<name>, comes between
// record_fields[record_params_at - 1] and record_fields[record_params_at].
inline constexpr std::size_t record_params_at = 2;
inline constexpr std::array<RecordField, 18> record_fields{{
    {"seed", "The seed the run is a function of.", [](const RunResult& r) -> FieldValue { return r.seed; }},
    {"diagonal", "The diagonal rule the run planned under.",
     [](const RunResult& r) -> FieldValue { return to_string(r.rule); }},
    {"status",
     "One of \"solved\" (a path was found), \"unreachable\" (the reference A*, or without one the grid's "
     "connectivity labels, proved the goal cannot be reached; nothing ran) or \"no_path\" (reachable, but no ant "
     "or individual ever arrived).",
     [](const RunResult& r) -> FieldValue { return to_string(r.status); }},
    {"length", "The best path's length in cells (inf without a path).",
     [](const RunResult& r) -> FieldValue { return r.length; }},
    {"optimal_length", "The exact optimum c* by the reference A*, in cells (inf when unreachable, NaN without a reference).",
     [](const RunResult& r) -> FieldValue { return r.optimal_length; }},
    {"found_iteration", "The 1-based history row at which length was first reached; 0 if never, or if reached before the first "
     "row (by the corridor phase).",
     [](const RunResult& r) -> FieldValue { return static_cast<long long>(r.found_iteration); }},
    {"iterations", "The history's rows, one an iteration run, GA generations included.",
     [](const RunResult& r) -> FieldValue { return static_cast<long long>(r.history.size()); }},
    {"ga_generations",
     "How many rows at the head of the history are GA generations (GA-ACA's GA phase; all of the GA's).",
     [](const RunResult& r) -> FieldValue { return static_cast<long long>(r.ga_generations); }},
    {"ants", "Ants (or GA individuals) per iteration.",
     [](const RunResult& r) -> FieldValue { return static_cast<long long>(r.ants); }},
    {"ant_steps", "The ants' moves, backtracks and drops over the run (0 for the GA).",
     [](const RunResult& r) -> FieldValue { return r.ant_steps; }},
    {"walks",
     "The colony's construction walks on the grid over the run, one an ant and iteration (relay legs' and the "
     "corridor's abstract walks apart; 0 for the GA and SA).",
     [](const RunResult& r) -> FieldValue { return r.walks; }},
    {"walk_steps", "Their steps, moves, backtracks and drops alike; walk_steps / walks is the mean construction walk.",
     [](const RunResult& r) -> FieldValue { return r.walk_steps; }},
    {"walks_cut", "How many of those walks the walk_limit stopped before they arrived or ran into a dead end.",
     [](const RunResult& r) -> FieldValue { return r.walks_cut; }},
    {"seconds", "Wall time of the run in seconds, the planner's alone (its setup included, the reference's not).",
     [](const RunResult& r) -> FieldValue { return r.seconds; }, true},
    {"cpu_seconds", "CPU time of the thread that ran it, in seconds, likewise (NaN where not measured).",
     [](const RunResult& r) -> FieldValue { return r.cpu_seconds; }, true},
    {"reference_seconds", "Wall time of the reference A* that gave optimal_length, in seconds (0 without one).",
     [](const RunResult& r) -> FieldValue { return r.reference_seconds; }, true},
    {"reference_cpu_seconds", "CPU time of the thread that ran the reference A*, in seconds (0 without one).",
     [](const RunResult& r) -> FieldValue { return r.reference_cpu_seconds; }, true},
    {"stopped_by", "What ended the run's last phase, one of \"iterations\", \"time_limit\" or \"stall\".",
     [](const RunResult& r) -> FieldValue { return to_string(r.stopped_by); }},
}};

// Calls visit(name, value) for each field in record order, parameters included. `name` is a
// std::string_view valid for the call; `value` is the FieldValue's alternative (a parameter's
// long long, double or std::string_view, as its table types it). The visitor decides how to
// write infinite and NaN numbers.
template <class Visitor>
void visit_record(const RunResult& r, Visitor&& visit) {
  using std::string_view;
  auto field = [&](const RecordField& f) { std::visit([&](const auto& v) { visit(f.name, v); }, f.get(r)); };
  for (std::size_t i = 0; i < record_params_at; ++i) field(record_fields[i]);
  std::string key;
  for (const ParamSpec& s : param_specs()) {
    key.assign("param_").append(s.name);
    std::visit(
        [&](const auto& v) {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>) visit(string_view(key), string_view(v));
          else visit(string_view(key), v);
        },
        param_value(r.params, s));
  }
  for (std::size_t i = record_params_at; i < record_fields.size(); ++i) field(record_fields[i]);
}

// One history column: a vector of History, one entry a row.
struct HistoryColumn {
  std::string_view name;
  std::string_view doc;
  std::variant<std::vector<double> History::*, std::vector<std::int32_t> History::*,
               std::vector<std::uint8_t> History::*>
      member;
  bool timing = false;  // a measured time, as RecordField::timing
};

// The numpy dtype of each HistoryColumn::member alternative, in order.
inline constexpr std::array<std::string_view, 3> column_dtypes{"float64", "int32", "uint8"};

inline constexpr std::array<HistoryColumn, 6> history_columns{{
    {"best", "The best-so-far length, in cells (inf before anything arrived).", &History::best},
    {"iteration_best", "The row's best length (inf when nothing arrived).", &History::iteration_best},
    {"mean", "The mean length of the row's paths that reached the goal (NaN when none did).", &History::mean},
    {"arrived", "How many reached the goal: ants, or GA individuals.", &History::arrived},
    {"phase", "0 for a GA generation, 1 for a colony iteration (a GA-ACA run's GA rows come first).",
     &History::phase},
    {"cpu_seconds", "The planner's CPU time spent by the row's end, in seconds, its setup included (NaN where not measured).",
     &History::cpu_seconds, true},
}};

// Calls visit(name, column) for each history column in order; `column` is a const std::vector<T>&.
template <class Visitor>
void visit_history(const History& h, Visitor&& visit) {
  for (const HistoryColumn& c : history_columns)
    std::visit([&](auto member) { visit(c.name, h.*member); }, c.member);
}

// The relative gap to the optimum, (length - c*) / c*: 0 at the optimum, inf without a path
// (length inf), NaN when c* is not positive and finite (start = goal, or unreachable).
inline double relative_gap(double length, double optimal_length) noexcept {
  if (length == std::numeric_limits<double>::infinity()) return length;
  if (!(optimal_length > 0) || !std::isfinite(optimal_length)) return std::numeric_limits<double>::quiet_NaN();
  return (length - optimal_length) / optimal_length;
}

// The mean share of a run's walkers that arrived, per history row: a GA row's (phase 0) over
// `population` individuals, a colony row's over `ants`, so that GA-ACA's GA generations do not
// count 40 of 20. NaN without rows, or when a row's walkers are none.
inline double arrival_rate(const std::vector<std::int32_t>& arrived, const std::vector<std::uint8_t>& phase,
                           long long population, long long ants) noexcept {
  if (arrived.empty() || phase.size() != arrived.size()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (std::size_t i = 0; i < arrived.size(); ++i) {
    const long long walkers = phase[i] == static_cast<std::uint8_t>(Phase::ga) ? population : ants;
    if (walkers <= 0) return std::numeric_limits<double>::quiet_NaN();
    sum += double(arrived[i]) / double(walkers);
  }
  return sum / double(arrived.size());
}

inline double arrival_rate(const RunResult& r) noexcept {
  return arrival_rate(r.history.arrived, r.history.phase, r.params.population, r.ants);
}

}  // namespace acoga
