// The planners: plan, plan_many, the parameter table and the run result. Parameters cross as a
// preset name plus a dict of overrides, set through the one C++ name table.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <algorithm>
#include <string>
#include <thread>
#include <vector>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "acoga/memory.hpp"
#include "acoga/planner.hpp"
#include "acoga/record.hpp"
#include "numpy_helpers.hpp"
#include "register.hpp"

namespace acoga::bindings {

namespace py = pybind11;

Params params_from(const std::string& preset_name, const py::dict& overrides) {
  Params p = preset(preset_name);
  for (const auto& [key, value] : overrides) {
    const auto name = key.cast<std::string>();
    if (py::isinstance<py::bool_>(value)) throw InvalidArgument("parameter '" + name + "' must not be a bool");
    if (py::isinstance<py::str>(value)) set_param(p, name, value.cast<std::string>());
    else if (py::isinstance<py::int_>(value)) {
      try {
        set_param(p, name, value.cast<long long>());
      } catch (const py::cast_error&) {
        throw InvalidArgument("parameter '" + name + "' is out of range");
      }
    } else if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")) set_param(p, name, value.cast<double>());
    else throw InvalidArgument("parameter '" + name + "' must be a number or a name");
  }
  validate(p);
  return p;
}

namespace {

// int, float or str, as the table types the value.
py::object to_python(const ParamValue& v) {
  return std::visit([](const auto& x) -> py::object { return py::cast(x); }, v);
}

py::object param_object(const Params& p, const ParamSpec& s) { return to_python(param_value(p, s)); }

py::dict params_dict(const Params& p) {
  py::dict d;
  for (const auto& s : param_specs()) d[py::str(std::string(s.name))] = param_object(p, s);
  return d;
}

// A field's value as Python has it: inf and NaN kept (the properties' view).
py::object field_object(const FieldValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::string_view>) return py::str(x.data(), x.size());
        else return py::cast(x);
      },
      v);
}

// The run's record fields (record.hpp) with JSON's view of numbers: no infinity or NaN, None.
py::dict record_dict(const RunResult& r) {
  py::dict d;
  visit_record(r, [&](std::string_view name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    const py::str key(name.data(), name.size());
    if constexpr (std::is_same_v<T, double>)
      d[key] = std::isfinite(value) ? py::object(py::float_(value)) : py::object(py::none());
    else if constexpr (std::is_same_v<T, std::string_view>)
      d[key] = py::str(value.data(), value.size());
    else
      d[key] = py::int_(value);
  });
  return d;
}

// A record.hpp table for the Python side to follow: one dict a row, its name, doc and, under
// `type_key`, what type_of says of it.
template <class Row, std::size_t N, class TypeOf>
py::list declaration(const std::array<Row, N>& rows, const char* type_key, TypeOf type_of) {
  py::list out;
  for (const Row& row : rows) {
    py::dict d;
    d["name"] = std::string(row.name);
    d[type_key] = std::string(type_of(row));
    d["doc"] = std::string(row.doc);
    out.append(d);
  }
  return out;
}

// The names of a declaration's rows that are measured times (their `timing` flag).
template <class Row, std::size_t N>
py::tuple timing_names(const std::array<Row, N>& rows) {
  py::list out;
  for (const Row& r : rows)
    if (r.timing) out.append(std::string(r.name));
  return py::tuple(out);
}

// A 1-D array viewing one history column of the result that `owner` holds.
template <class T>
py::array column(const std::vector<T>& v, const py::object& owner) {
  return read_only(py::array_t<T>({static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(T))}, v.data(), owner));
}

// Cells as serials, copied into an array of its own.
py::array_t<long long> serials(const Path& path) {
  std::vector<long long> s(path.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = Grid::serial_of(path[i]);
  return to_numpy(std::move(s));
}

// One snapshot as a dict; its field a read-only view on the result that `owner` holds.
py::dict snapshot_dict(const Snapshot& s, const py::object& owner) {
  py::dict d;
  d["iteration"] = s.iteration;
  d["phase"] = static_cast<int>(s.phase);
  d["iteration_best"] = serials(s.iteration_best);
  d["best"] = serials(s.best);
  d["pheromone"] = s.pheromone.empty() ? py::object(py::none()) : py::object(column(s.pheromone, owner));
  if (s.phase == Phase::ga) {
    py::list population;
    for (const Path& p : s.population) population.append(serials(p));
    d["population"] = population;
  } else {
    d["population"] = py::none();
  }
  return d;
}

struct Query {
  const Grid& grid;
  Cell start, goal;
  DiagonalRule rule;
};

Query query(const Grid& g, long long start, long long goal, const std::string& diagonal) {
  const DiagonalRule rule = parse_diagonal_rule(diagonal);
  const Cell s = g.cell_of_serial(start, "start"), t = g.cell_of_serial(goal, "goal");
  g.require_free(s, "start");
  g.require_free(t, "goal");
  return {g, s, t, rule};
}

}  // namespace

void register_planners(py::module_& m) {
  py::list algorithms;
  for (const AlgorithmSpec& a : registry()) algorithms.append(std::string(a.name));
  m.attr("ALGORITHMS") = py::tuple(algorithms);
  m.def("algorithm_specs", [] {
    py::list out;
    for (const AlgorithmSpec& a : registry()) {
      py::dict d;
      d["name"] = std::string(a.name);
      d["label"] = std::string(a.label);
      d["thesis"] = a.thesis;
      d["pheromone"] = a.pheromone;
      d["population"] = a.population;
      py::list phases;
      for (int i = 0; i < a.phase_count; ++i) {
        const PhaseSpec& ph = a.phases[static_cast<std::size_t>(i)];
        py::dict p;
        p["kind"] = static_cast<int>(ph.kind);
        p["rows"] = std::string(ph.rows);
        p["paths"] = std::string(ph.paths);
        phases.append(p);
      }
      d["phases"] = py::tuple(phases);
      py::list params;
      for (const ParamSpec& s : param_specs())
        if (reads_param(a, s.name)) params.append(std::string(s.name));
      d["params"] = py::tuple(params);
      d["color"] = std::string(a.color);
      d["summary"] = std::string(a.summary);
      out.append(d);
    }
    return out;
  }, "The planners' registry (registry.hpp), one dict a planner, in its order.");
  py::list presets, preset_rows;
  for (const PresetInfo& s : preset_table) {
    presets.append(std::string(s.name));
    py::dict d;
    d["name"] = std::string(s.name);
    d["adds"] = std::string(s.adds);
    d["purpose"] = std::string(s.purpose);
    preset_rows.append(d);
  }
  m.attr("PRESETS") = py::tuple(presets);
  m.attr("PRESET_TABLE") = py::tuple(preset_rows);

  m.def("param_specs", [] {
    py::list out;
    const Params defaults, thesis = preset("thesis");
    std::vector<Params> each;
    for (auto name : preset_names) each.push_back(preset(name));
    for (const auto& s : param_specs()) {
      py::dict d;
      d["name"] = std::string(s.name);
      d["kind"] = s.kind == ParamSpec::Kind::integer ? "int" : s.kind == ParamSpec::Kind::real ? "float" : "choice";
      d["min"] = s.min;
      d["max"] = s.max;
      d["min_exclusive"] = s.min_exclusive;
      py::list choices;
      for (int i = 0; i < s.choice_count(); ++i) choices.append(std::string(s.choices[static_cast<std::size_t>(i)]));
      d["choices"] = py::tuple(choices);
      d["default"] = param_object(defaults, s);
      d["thesis"] = param_object(thesis, s);
      py::dict by_preset;
      for (std::size_t i = 0; i < each.size(); ++i) by_preset[py::str(std::string(preset_names[i]))] = param_object(each[i], s);
      d["presets"] = by_preset;
      d["doc"] = std::string(s.doc);
      out.append(d);
    }
    return out;
  });
  m.def("resolve_params", [](const std::string& preset_name, const py::dict& overrides) {
    return params_dict(params_from(preset_name, overrides));
  }, py::arg("preset"), py::arg("params"));
  m.def("parse_param", [](const std::string& name, const std::string& text) { return to_python(parse_param(name, text)); },
        py::arg("name"), py::arg("text"),
        "The value command-line text gives a parameter (int, float or str), checked against its range.");

  m.def("record_fields", [] {
    return declaration(record_fields, "type", [](const RecordField& f) { return field_python_types[f.get(RunResult{}).index()]; });
  }, "The run record's scalar fields in order, parameters aside: dicts of name, type and doc.");
  m.def("timing_fields", [] { return timing_names(record_fields); },
        "The record's measured times: two runs of one seed agree on every other field.");
  m.def("timing_columns", [] { return timing_names(history_columns); },
        "The history's measured columns, as timing_fields() for the record's fields.");
  m.def("history_columns", [] {
    return declaration(history_columns, "dtype", [](const HistoryColumn& c) { return column_dtypes[c.member.index()]; });
  }, "The history's columns in order: dicts of name, dtype and doc.");
  m.def("relative_gap", &relative_gap, py::arg("length"), py::arg("optimal_length"),
        "(length - c*) / c*: inf without a path (length inf), NaN when c* is not positive and finite.");
  m.def("arrival_rate", py::overload_cast<const std::vector<std::int32_t>&, const std::vector<std::uint8_t>&, long long,
                                          long long>(&arrival_rate),
        py::arg("arrived"), py::arg("phase"), py::arg("population"), py::arg("ants"),
        "The mean share of walkers that arrived per history row (GA rows over population, colony rows over "
        "ants); NaN without rows or walkers.");

  py::class_<PlanOutput> run_result(m, "RunResult");
  for (const RecordField& f : record_fields) {
    const std::string name(f.name), doc(f.doc);
    run_result.def_property_readonly(
        name.c_str(), [get = f.get](const PlanOutput& o) { return field_object(get(o.result)); }, doc.c_str());
  }
  run_result
      .def_property_readonly("path", [](const PlanOutput& o) {
        std::vector<long long> s(o.result.path.size());
        for (std::size_t i = 0; i < s.size(); ++i) s[i] = Grid::serial_of(o.result.path[i]);
        return s;
      })
      .def_property_readonly("params", [](const PlanOutput& o) { return params_dict(o.result.params); })
      .def("record", [](const PlanOutput& o) { return record_dict(o.result); },
           "The run's record fields, in order; infinite or NaN numbers as None.")
      .def("history", [](const py::object& self) {
        py::dict d;
        visit_history(self.cast<const PlanOutput&>().result.history, [&](std::string_view name, const auto& values) {
          d[py::str(name.data(), name.size())] = column(values, self);
        });
        return d;
      }, "History columns as numpy views on the result.")
      .def("pheromone", [](const py::object& self) -> py::object {
        const ops::PheromoneArray& tau = self.cast<const PlanOutput&>().pheromone;
        if (tau.size() == 0) return py::none();
        // A const reference: pybind11 makes a read-only view that keeps the result alive.
        return py::cast(tau, py::return_value_policy::reference_internal, self);
      }, "The final pheromone field, cells x 8 directions (None unless kept).")
      .def("snapshots", [](const py::object& self) {
        py::list out;
        for (const Snapshot& s : self.cast<const PlanOutput&>().result.snapshots.frames) out.append(snapshot_dict(s, self));
        return out;
      }, "The run's snapshots, one dict a frame (empty unless asked for).")
      .def_property_readonly("snapshots_truncated", [](const PlanOutput& o) { return o.result.snapshots.truncated; })
      .def_property_readonly("snapshot_bytes", [](const PlanOutput& o) { return o.result.snapshots.bytes; });

  m.def(
      "plan",
      [](const Grid& g, long long start, long long goal, const std::string& algorithm, std::uint64_t seed,
         const std::string& diagonal, const std::string& preset_name, const py::dict& overrides, bool keep_pheromone,
         int snapshot_every, double snapshot_max_bytes, bool reference) {
        const Query q = query(g, start, goal, diagonal);
        const Algorithm a = parse_algorithm(algorithm);
        const Params p = params_from(preset_name, overrides);
        require_memory(q.grid, p, 1);
        PlanOptions options{keep_pheromone};
        options.snapshots.every = snapshot_every;
        options.snapshots.max_bytes = snapshot_max_bytes;
        options.reference = reference;
        py::gil_scoped_release release;
        return plan_with(q.grid, q.start, q.goal, q.rule, a, p, seed, options);
      },
      py::arg("grid"), py::arg("start"), py::arg("goal"), py::arg("algorithm"), py::arg("seed"), py::arg("diagonal"),
      py::arg("preset"), py::arg("params"), py::arg("keep_pheromone"), py::arg("snapshot_every") = 0,
      py::arg("snapshot_max_bytes") = SnapshotOptions{}.max_bytes, py::arg("reference") = true);

  m.def(
      "plan_many",
      [](const Grid& g, long long start, long long goal, const std::string& algorithm,
         const std::vector<std::uint64_t>& seeds, int workers, const std::string& diagonal,
         const std::string& preset_name, const py::dict& overrides, bool keep_pheromone, bool reference) {
        const Query q = query(g, start, goal, diagonal);
        const Algorithm a = parse_algorithm(algorithm);
        const Params p = params_from(preset_name, overrides);
        const long long threads = workers > 0 ? workers : std::max(1u, std::thread::hardware_concurrency());
        require_memory(q.grid, p, std::min<long long>(threads, std::max<long long>(1, static_cast<long long>(seeds.size()))));
        PlanOptions options{keep_pheromone};
        options.reference = reference;
        py::gil_scoped_release release;
        return plan_many(q.grid, q.start, q.goal, q.rule, a, p, seeds, workers, options);
      },
      py::arg("grid"), py::arg("start"), py::arg("goal"), py::arg("algorithm"), py::arg("seeds"), py::arg("workers"),
      py::arg("diagonal"), py::arg("preset"), py::arg("params"), py::arg("keep_pheromone"), py::arg("reference") = true);
}

}  // namespace acoga::bindings
