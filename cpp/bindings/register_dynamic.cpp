// Planning on a map that changes: D* Lite (dstar_lite.hpp). Cells cross as serials; every
// verb releases the GIL, and one object's verbs are serialised (it is one robot's state).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mutex>
#include <string>
#include <vector>

#include "acoga/dstar_lite.hpp"
#include "acoga/planner.hpp"
#include "register.hpp"

namespace acoga::bindings {

namespace py = pybind11;

namespace {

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
