// Grid, Moving AI files, path utilities and A*. Cells cross this boundary as the thesis's
// serial numbers (index + 1); rules cross as their names.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "acoga/astar.hpp"
#include "acoga/distance_matrix.hpp"
#include "acoga/grid.hpp"
#include "acoga/io/movingai.hpp"
#include "acoga/path.hpp"
#include "numpy_helpers.hpp"
#include "register.hpp"

namespace acoga::bindings {

namespace py = pybind11;
using Serials = py::array_t<long long, py::array::c_style | py::array::forcecast>;

namespace {

Grid grid_from_top_first(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 2)
    throw InvalidArgument("a grid needs a 2-D array, got " + std::to_string(a.ndim()) + " dimensions");
  const auto h = a.shape(0), w = a.shape(1);
  Grid::check_size(w, h);
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(w * h));
  const std::uint8_t* src = a.data();
  for (py::ssize_t r = 0; r < h; ++r)
    std::copy_n(src + r * w, w, cells.begin() + (h - 1 - r) * w);
  return Grid(static_cast<int>(w), static_cast<int>(h), std::move(cells));
}

// A read-only (H, W) view, row 0 = the top row, on the grid's own bottom-first storage: a
// negative row stride, no copy. The array keeps the grid alive.
py::array top_first_view(const py::object& self) {
  const Grid& g = self.cast<const Grid&>();
  const auto w = static_cast<py::ssize_t>(g.width());
  const auto h = static_cast<py::ssize_t>(g.height());
  return read_only(py::array(py::dtype::of<std::uint8_t>(), {h, w}, {-w, py::ssize_t{1}},
                             g.data() + (h - 1) * w, self));
}

Path cells_of(const Grid& g, const Serials& serials) {
  if (serials.ndim() != 1) throw InvalidArgument("a path is a 1-D sequence of cell serials");
  Path p(static_cast<std::size_t>(serials.size()));
  const long long* s = serials.data();
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Off-map serials are kept (as -1) so that check_path can say which one is wrong.
    p[i] = (s[i] >= 1 && s[i] <= g.size()) ? static_cast<Cell>(s[i] - 1) : Cell{-1};
  }
  return p;
}

py::array_t<long long> serials_of(const Path& p) {
  std::vector<long long> s(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) s[i] = Grid::serial_of(p[i]);
  return to_numpy(std::move(s));
}

}  // namespace

void register_grid(py::module_& m) {
  py::list rules;
  for (DiagonalRule r : all_diagonal_rules) rules.append(std::string(to_string(r)));
  m.attr("DIAGONAL_RULES") = py::tuple(rules);
  m.attr("DEFAULT_DIAGONAL_RULE") = std::string(to_string(default_diagonal_rule));
  m.attr("MAX_GRID_CELLS") = max_grid_cells;
  m.attr("MAX_DISTANCE_MATRIX_CELLS") = max_distance_matrix_cells;

  py::class_<Grid>(m, "Grid")
      .def(py::init(&grid_from_top_first), py::arg("blocked"),
           "Grid from an (H, W) array, row 0 = the top row, non-zero = obstacle.")
      .def_property_readonly("width", &Grid::width)
      .def_property_readonly("height", &Grid::height)
      .def_property_readonly("size", &Grid::size)
      .def_property_readonly("obstacle_count", &Grid::obstacle_count)
      .def("is_free",
           [](const Grid& g, long long serial) { return g.free(g.cell_of_serial(serial)); },
           py::arg("serial"))
      .def("to_array", &top_first_view, "Read-only (H, W) uint8 view, row 0 = the top row.")
      .def("to_movingai", &io::format_map)
      .def("__eq__", [](const Grid& a, const Grid& b) { return a == b; }, py::is_operator())
      .def(py::pickle([](const Grid& g) { return py::make_tuple(g.width(), g.height(), py::bytes(reinterpret_cast<const char*>(g.data()), static_cast<std::size_t>(g.size()))); },
                      [](const py::tuple& t) {
                        const auto bytes = t[2].cast<std::string>();
                        return Grid(t[0].cast<int>(), t[1].cast<int>(), std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
                      }));

  m.def("read_map", &io::read_map, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Read a Moving AI .map file.");
  m.def("parse_map", [](const std::string& text, const std::string& source) { return io::parse_map(text, source); },
        py::arg("text"), py::arg("source") = "<string>");

  py::class_<io::Scenario>(m, "Scenario")
      .def_readonly("bucket", &io::Scenario::bucket)
      .def_readonly("map", &io::Scenario::map)
      .def_readonly("map_width", &io::Scenario::map_width)
      .def_readonly("map_height", &io::Scenario::map_height)
      .def_readonly("start_x", &io::Scenario::start_x)
      .def_readonly("start_y", &io::Scenario::start_y)
      .def_readonly("goal_x", &io::Scenario::goal_x)
      .def_readonly("goal_y", &io::Scenario::goal_y)
      .def_readonly("optimal_length", &io::Scenario::optimal_length)
      .def_readonly("line", &io::Scenario::line)
      .def_property_readonly("marked_unreachable", &io::Scenario::marked_unreachable)
      .def("start_serial", [](const io::Scenario& s, const Grid& g) { return Grid::serial_of(s.start_cell(g)); })
      .def("goal_serial", [](const io::Scenario& s, const Grid& g) { return Grid::serial_of(s.goal_cell(g)); });
  m.def("read_scenarios", &io::read_scenarios, py::arg("path"), py::call_guard<py::gil_scoped_release>());

  const auto search = [](const Grid& g, long long start, long long goal, const std::string& rule) {
    const DiagonalRule r = parse_diagonal_rule(rule);
    const Cell s = g.cell_of_serial(start, "start"), t = g.cell_of_serial(goal, "goal");
    py::gil_scoped_release release;
    return shortest_path(g, s, t, r);
  };
  m.def(
      "shortest_path",
      [search](const Grid& g, long long start, long long goal, const std::string& rule) {
        const ShortestPath sp = search(g, start, goal, rule);
        return std::make_pair(sp.length, serials_of(sp.path));
      },
      py::arg("grid"), py::arg("start"), py::arg("goal"), py::arg("diagonal"));
  m.def(
      "astar",
      [search](const Grid& g, long long start, long long goal, const std::string& rule) {
        const ShortestPath sp = search(g, start, goal, rule);
        return std::make_tuple(sp.length, serials_of(sp.path), sp.expansions);
      },
      py::arg("grid"), py::arg("start"), py::arg("goal"), py::arg("diagonal"),
      "shortest_path with the cells the search expanded, counted as DStarLite.expansions counts its own.");

  m.def(
      "check_path",
      [](const Grid& g, long long start, long long goal, const Serials& path, const std::string& rule) {
        const auto moves = move_table(g, parse_diagonal_rule(rule));
        const Cell s = g.cell_of_serial(start, "start"), t = g.cell_of_serial(goal, "goal");
        const PathCheck c = check_path(g, *moves, s, t, cells_of(g, path));
        return std::make_pair(c.valid, c.reason);
      },
      py::arg("grid"), py::arg("start"), py::arg("goal"), py::arg("path"), py::arg("diagonal"));

  m.def(
      "first_illegal_step",
      [](const Grid& g, const Serials& path, const std::string& rule) {
        return first_illegal_step(g, parse_diagonal_rule(rule), cells_of(g, path));
      },
      py::arg("grid"), py::arg("path"), py::arg("diagonal"),
      "The index i of the first step path[i] -> path[i + 1] the grid makes illegal under the rule, or -1.");

  m.def(
      "path_length",
      [](const Grid& g, const Serials& path) {
        const Path p = cells_of(g, path);
        for (std::size_t i = 0; i < p.size(); ++i)
          if (p[i] < 0) throw InvalidArgument("path cell at position " + std::to_string(i) + " is off the map");
        return path_length(g, p);
      },
      py::arg("grid"), py::arg("path"));

  m.def(
      "erase_loops",
      [](const Serials& path) {
        if (path.ndim() != 1) throw InvalidArgument("a path is a 1-D sequence of cell serials");
        Path p(static_cast<std::size_t>(path.size()));
        for (std::size_t i = 0; i < p.size(); ++i) {
          const long long s = path.data()[i];
          if (s < 1 || s > max_grid_cells) throw InvalidArgument("cell serial " + std::to_string(s) + " is out of range");
          p[i] = static_cast<Cell>(s - 1);
        }
        return serials_of(erase_loops(p));
      },
      py::arg("path"));

  m.def(
      "neighbors",
      [](const Grid& g, long long serial, const std::string& rule) {
        const auto moves = move_table(g, parse_diagonal_rule(rule));
        const Cell c = g.cell_of_serial(serial);
        std::vector<long long> out;
        for (int d = 0; d < direction_count; ++d)
          if (moves->allows(c, d)) out.push_back(Grid::serial_of(moves->neighbor(c, d)));
        return out;
      },
      py::arg("grid"), py::arg("serial"), py::arg("diagonal"));

  m.def("distance_matrix", &distance_matrix, py::arg("grid"), py::call_guard<py::gil_scoped_release>());
}

}  // namespace acoga::bindings
