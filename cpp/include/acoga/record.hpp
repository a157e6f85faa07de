// The scalar fields of one run's record, said once: acoga-bench's records and the Python
// RunResult.record() are both made by visiting them, so a field is named in one place.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "acoga/params.hpp"
#include "acoga/result.hpp"

namespace acoga {

// Calls visit(name, value) for each field, in this order: seed, diagonal (the rule's name),
// param_<name> for every parameter of the table, status, length, optimal_length,
// found_iteration, iterations (history rows), ga_generations, ants, ant_steps, seconds,
// cpu_seconds, stopped_by. `name` is a std::string_view valid for the call; `value` is a std::uint64_t (the
// seed), long long, double or std::string_view. Doubles may be infinite (length without a path,
// optimal_length when unreachable) or NaN (cpu_seconds where not measured): the visitor decides
// how to write those.
template <class Visitor>
void visit_record(const RunResult& r, Visitor&& visit) {
  using std::string_view;
  visit(string_view("seed"), r.seed);
  visit(string_view("diagonal"), to_string(r.rule));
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
  visit(string_view("status"), to_string(r.status));
  visit(string_view("length"), r.length);
  visit(string_view("optimal_length"), r.optimal_length);
  visit(string_view("found_iteration"), static_cast<long long>(r.found_iteration));
  visit(string_view("iterations"), static_cast<long long>(r.history.size()));
  visit(string_view("ga_generations"), static_cast<long long>(r.ga_generations));
  visit(string_view("ants"), static_cast<long long>(r.ants));
  visit(string_view("ant_steps"), r.ant_steps);
  visit(string_view("seconds"), r.seconds);
  visit(string_view("cpu_seconds"), r.cpu_seconds);
  visit(string_view("stopped_by"), to_string(r.stopped_by));
}

}  // namespace acoga
