// Planning on a map that changes: the planning session (session.hpp) and D* Lite
// (dstar_lite.hpp). Cells cross as serials; every verb releases the GIL, and one object's verbs
// are serialised (it is one robot's state).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "acoga/dstar_lite.hpp"
#include "acoga/memory.hpp"
#include "acoga/planner.hpp"
#include "acoga/session.hpp"
#include "register.hpp"

namespace acoga::bindings {

namespace py = pybind11;

namespace {

// One robot's planner and the lock that serialises its verbs.
template <class T>
struct Box {
  T object;
  std::mutex busy;
  template <class... A>
  explicit Box(A&&... a) : object(std::forward<A>(a)...) {}
};

std::vector<Cell> cells_of(const Grid& g, const std::vector<long long>& serials, const char* what) {
  std::vector<Cell> out;
  out.reserve(serials.size());
  for (long long s : serials) out.push_back(g.cell_of_serial(s, what));
  return out;
}

PlanOutput output(PlanOutput o) { return o; }
PlanOutput output(RunResult r) {
  PlanOutput o;
  o.result = std::move(r);
  return o;
}

// The verbs both share: plan, replan, update and the map as it now is.
template <class T>
void def_verbs(py::class_<Box<T>>& c) {
  c.def("plan", [](Box<T>& b, long long start, long long goal) {
       const Grid& g = b.object.grid();
       const Cell s = g.cell_of_serial(start, "start"), t = g.cell_of_serial(goal, "goal");
       py::gil_scoped_release release;
       const std::lock_guard<std::mutex> lock(b.busy);
       return output(b.object.plan(s, t));
     }, py::arg("start"), py::arg("goal"))
      .def("replan", [](Box<T>& b, long long start) {
        const Cell s = b.object.grid().cell_of_serial(start, "start");
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(b.busy);
        return output(b.object.replan(s));
      }, py::arg("start"))
      .def("update", [](Box<T>& b, const std::vector<long long>& blocked, const std::vector<long long>& freed) {
        const Grid& g = b.object.grid();
        const std::vector<Cell> on = cells_of(g, blocked, "blocked cell"), off = cells_of(g, freed, "freed cell");
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(b.busy);
        b.object.update(on, off);
      }, py::arg("blocked"), py::arg("freed"))
      .def("first_illegal_step", [](Box<T>& b, const std::vector<long long>& path) {
        const std::lock_guard<std::mutex> lock(b.busy);
        const Grid& g = b.object.grid();
        return first_illegal_step(g, b.object.rule(), cells_of(g, path, "path cell"));
      }, py::arg("path"))
      .def_property_readonly("grid", [](Box<T>& b) {
        const std::lock_guard<std::mutex> lock(b.busy);
        return Grid(b.object.grid());
      });
}

}  // namespace

void register_dynamic(py::module_& m) {
  py::list reuses;
  for (Reuse r : all_reuses) reuses.append(std::string(to_string(r)));
  m.attr("REUSES") = py::tuple(reuses);
  m.attr("DEFAULT_RESET_RADIUS") = default_reset_radius;
  m.def("stream_seed", &stream_seed, py::arg("seed"), py::arg("k"),
        "The seed of plan k of a session seeded `seed` (k = 0: the seed itself).");

  py::class_<Box<Session>> session(m, "Session");
  session.def(py::init([](const Grid& g, const std::string& algorithm, const std::string& diagonal, std::uint64_t seed,
                          const std::string& reuse, const std::string& preset_name, const py::dict& overrides,
                          bool reference, double reset_radius) {
                Params p = params_from(preset_name, overrides);
                require_memory(g, p, 1);
                return std::make_unique<Box<Session>>(g, parse_algorithm(algorithm), parse_diagonal_rule(diagonal),
                                                      std::move(p), seed, parse_reuse(reuse), reference, reset_radius);
              }),
              py::arg("grid"), py::arg("algorithm"), py::arg("diagonal"), py::arg("seed"), py::arg("reuse"),
              py::arg("preset"), py::arg("params"), py::arg("reference"), py::arg("reset_radius"));
  def_verbs(session);
  session.def_property_readonly("replans", [](Box<Session>& b) {
    const std::lock_guard<std::mutex> lock(b.busy);
    return b.object.replans();
  });

  py::class_<Box<DStarLite>> dstar(m, "DStarLite");
  dstar.def(py::init([](const Grid& g, const std::string& diagonal) {
              return std::make_unique<Box<DStarLite>>(g, parse_diagonal_rule(diagonal));
            }),
            py::arg("grid"), py::arg("diagonal"));
  def_verbs(dstar);
  dstar.def_property_readonly("expansions", [](Box<DStarLite>& b) {
         const std::lock_guard<std::mutex> lock(b.busy);
         return b.object.expansions();
       })
      .def_property_readonly("diagonal", [](const Box<DStarLite>& b) { return std::string(to_string(b.object.rule())); })
      .def_property_readonly("goal", [](Box<DStarLite>& b) -> py::object {
        const std::lock_guard<std::mutex> lock(b.busy);
        if (!b.object.planned()) return py::none();
        return py::int_(Grid::serial_of(b.object.goal()));
      });
}

}  // namespace acoga::bindings
