// Planning on a map that changes: the planning session (session.hpp) and D* Lite
// (dstar_lite.hpp). Cells cross as serials; every verb releases the GIL, and one object's verbs
// are serialised (it is one robot's state).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mutex>
#include <string>
#include <vector>

#include "acoga/dstar_lite.hpp"
#include "acoga/memory.hpp"
#include "acoga/planner.hpp"
#include "acoga/session.hpp"
#include "register.hpp"

namespace acoga::bindings {

namespace py = pybind11;

namespace {

struct SessionBox {
  Session session;
  std::mutex busy;
  SessionBox(const Grid& g, Algorithm a, DiagonalRule rule, Params p, std::uint64_t seed, Reuse reuse, bool reference,
             double reset_radius)
      : session(g, a, rule, std::move(p), seed, reuse, reference, reset_radius) {}
};

struct DStarLiteBox {
  DStarLite search;
  std::mutex busy;
  DStarLiteBox(const Grid& g, DiagonalRule rule) : search(g, rule) {}
};

std::vector<Cell> cells_of(const Grid& g, const std::vector<long long>& serials, const char* what) {
  std::vector<Cell> out;
  out.reserve(serials.size());
  for (long long s : serials) out.push_back(g.cell_of_serial(s, what));
  return out;
}

PlanOutput output(RunResult r) {
  PlanOutput o;
  o.result = std::move(r);
  return o;
}

}  // namespace

void register_dynamic(py::module_& m) {
  py::list reuses;
  for (Reuse r : all_reuses) reuses.append(std::string(to_string(r)));
  m.attr("REUSES") = py::tuple(reuses);
  m.attr("DEFAULT_RESET_RADIUS") = default_reset_radius;
  m.def("stream_seed", &stream_seed, py::arg("seed"), py::arg("k"),
        "The seed of plan k of a session seeded `seed` (k = 0: the seed itself).");

  py::class_<SessionBox>(m, "Session")
      .def(py::init([](const Grid& g, const std::string& algorithm, const std::string& diagonal, std::uint64_t seed,
                       const std::string& reuse, const std::string& preset_name, const py::dict& overrides,
                       bool reference, double reset_radius) {
             const Algorithm a = parse_algorithm(algorithm);
             const DiagonalRule rule = parse_diagonal_rule(diagonal);
             const Reuse r = parse_reuse(reuse);
             Params p = params_from(preset_name, overrides);
             require_memory(g, p, 1);
             return std::make_unique<SessionBox>(g, a, rule, std::move(p), seed, r, reference, reset_radius);
           }),
           py::arg("grid"), py::arg("algorithm"), py::arg("diagonal"), py::arg("seed"), py::arg("reuse"),
           py::arg("preset"), py::arg("params"), py::arg("reference"), py::arg("reset_radius"))
      .def("plan", [](SessionBox& b, long long start, long long goal) {
        const Grid& g = b.session.grid();
        const Cell s = g.cell_of_serial(start, "start"), t = g.cell_of_serial(goal, "goal");
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(b.busy);
        return b.session.plan(s, t);
      }, py::arg("start"), py::arg("goal"))
      .def("replan", [](SessionBox& b, long long start) {
        const Cell s = b.session.grid().cell_of_serial(start, "start");
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(b.busy);
        return b.session.replan(s);
      }, py::arg("start"))
      .def("update", [](SessionBox& b, const std::vector<long long>& blocked, const std::vector<long long>& freed) {
        const Grid& g = b.session.grid();
        const std::vector<Cell> on = cells_of(g, blocked, "blocked cell"), off = cells_of(g, freed, "freed cell");
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(b.busy);
        b.session.update(on, off);
      }, py::arg("blocked"), py::arg("freed"))
      .def_property_readonly("grid", [](SessionBox& b) {
        const std::lock_guard<std::mutex> lock(b.busy);
        return Grid(b.session.grid());
      })
      .def_property_readonly("replans", [](SessionBox& b) {
        const std::lock_guard<std::mutex> lock(b.busy);
        return b.session.replans();
      });

  py::class_<DStarLiteBox>(m, "DStarLite")
      .def(py::init([](const Grid& g, const std::string& diagonal) {
             return std::make_unique<DStarLiteBox>(g, parse_diagonal_rule(diagonal));
           }),
           py::arg("grid"), py::arg("diagonal"))
      .def("plan", [](DStarLiteBox& b, long long start, long long goal) {
        const Grid& g = b.search.grid();
        const Cell s = g.cell_of_serial(start, "start"), t = g.cell_of_serial(goal, "goal");
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(b.busy);
        return output(b.search.plan(s, t));
      }, py::arg("start"), py::arg("goal"))
      .def("replan", [](DStarLiteBox& b, long long start) {
        const Cell s = b.search.grid().cell_of_serial(start, "start");
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(b.busy);
        return output(b.search.replan(s));
      }, py::arg("start"))
      .def("update", [](DStarLiteBox& b, const std::vector<long long>& blocked, const std::vector<long long>& freed) {
        const Grid& g = b.search.grid();
        const std::vector<Cell> on = cells_of(g, blocked, "blocked cell"), off = cells_of(g, freed, "freed cell");
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(b.busy);
        b.search.update(on, off);
      }, py::arg("blocked"), py::arg("freed"))
      .def_property_readonly("expansions", [](DStarLiteBox& b) {
        const std::lock_guard<std::mutex> lock(b.busy);
        return b.search.expansions();
      })
      .def_property_readonly("grid", [](DStarLiteBox& b) {
        const std::lock_guard<std::mutex> lock(b.busy);
        return Grid(b.search.grid());
      })
      .def_property_readonly("diagonal", [](const DStarLiteBox& b) { return std::string(to_string(b.search.rule())); })
      .def_property_readonly("goal", [](DStarLiteBox& b) -> py::object {
        const std::lock_guard<std::mutex> lock(b.busy);
        if (!b.search.planned()) return py::none();
        return py::int_(Grid::serial_of(b.search.goal()));
      });
}

}  // namespace acoga::bindings
