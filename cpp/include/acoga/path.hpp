// Path utilities shared by every planner and check: length, validity under a rule, loop erasure.
// A path is a sequence of cell indices from start to goal.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <string>
#include <unordered_map>
#include <vector>

#include "acoga/detail/cell_positions.hpp"
#include "acoga/grid.hpp"
#include "acoga/moves.hpp"

namespace acoga {

using Path = std::vector<Cell>;

// Euclidean distance between cell centres: the step cost (1 or sqrt 2) for a legal move, and
// the thesis's DISTANCE (its Definition 3) for any two cells.
inline double cell_distance(const Grid& grid, Cell a, Cell b) noexcept {
  const int dx = std::abs(grid.x_of(a) - grid.x_of(b));
  const int dy = std::abs(grid.y_of(a) - grid.y_of(b));
  if (dx <= 1 && dy <= 1) return (dx & dy) ? sqrt2 : double(dx | dy);
  return std::hypot(double(dx), double(dy));
}

// The length of a shortest path on an open map: octile (Manhattan when diagonals are never
// allowed). A lower bound of every path's length between the two cells, and A*'s heuristic.
inline double octile_distance(const Grid& grid, Cell a, Cell b, DiagonalRule rule) noexcept {
  const int dx = std::abs(grid.x_of(a) - grid.x_of(b));
  const int dy = std::abs(grid.y_of(a) - grid.y_of(b));
  if (rule == DiagonalRule::never) return double(dx + dy);
  return double(std::max(dx, dy) - std::min(dx, dy)) + sqrt2 * std::min(dx, dy);
}

// Sum of the distances between consecutive cells. Also defined for schematic sequences whose
// consecutive cells are not adjacent (the thesis's worked examples measure those this way).
// Unit steps are counted and summed as orthogonal + diagonal * sqrt 2, so that two paths with
// the same moves in another order have exactly the same length.
inline double path_length(const Grid& grid, const Path& path) noexcept {
  long long orthogonal = 0, diagonal = 0;
  double other = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int dx = std::abs(grid.x_of(path[i - 1]) - grid.x_of(path[i]));
    const int dy = std::abs(grid.y_of(path[i - 1]) - grid.y_of(path[i]));
    if (dx <= 1 && dy <= 1)
      (dx & dy ? diagonal : orthogonal) += dx | dy;
    else
      other += std::hypot(double(dx), double(dy));
  }
  return double(orthogonal) + double(diagonal) * sqrt2 + other;
}

struct PathCheck {
  bool valid = true;
  std::string reason;  // empty when valid
  explicit operator bool() const noexcept { return valid; }
};

// Starts at start, ends at goal, every cell on the map and free, every step a legal move under
// the move table's rule, no cell twice.
inline PathCheck check_path(const Grid& grid, const MoveTable& moves, Cell start, Cell goal,
                            const Path& path) {
  auto fail = [](std::string why) { return PathCheck{false, std::move(why)}; };
  auto serial = [](Cell c) { return std::to_string(Grid::serial_of(c)); };
  if (path.empty()) return fail("path is empty");
  if (path.front() != start) return fail("path starts at " + serial(path.front()) + ", not at start " + serial(start));
  if (path.back() != goal) return fail("path ends at " + serial(path.back()) + ", not at goal " + serial(goal));
  std::unordered_map<Cell, std::size_t> seen;
  seen.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Cell c = path[i];
    if (!grid.contains(c)) return fail("cell " + serial(c) + " at position " + std::to_string(i) + " is off the map");
    if (grid.blocked(c)) return fail("cell " + serial(c) + " at position " + std::to_string(i) + " is an obstacle");
    if (!seen.emplace(c, i).second) return fail("cell " + serial(c) + " is visited twice");
    if (i > 0 && moves.direction_between(path[i - 1], c) < 0)
      return fail("step " + serial(path[i - 1]) + " -> " + serial(c) + " is not a legal move under rule " +
                  std::string(to_string(moves.rule())));
  }
  return {};
}

// The index i of the first step path[i] -> path[i + 1] that the grid makes illegal under the
// rule (a cell blocked or off the map, not a neighbour, a diagonal the rule forbids), or -1 when
// every step is legal; a path whose first cell is blocked fails at 0. Builds no move table, so it
// costs the path's length, not the map's: what a robot asks of its plan after each change it senses.
inline std::ptrdiff_t first_illegal_step(const Grid& grid, DiagonalRule rule, const Path& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Cell c = path[i];
    if (!grid.contains(c) || grid.blocked(c)) return static_cast<std::ptrdiff_t>(i == 0 ? 0 : i - 1);
    if (i == 0) continue;
    const Cell a = path[i - 1];
    const int ax = grid.x_of(a), ay = grid.y_of(a);
    const int d = direction_of(grid.x_of(c) - ax, grid.y_of(c) - ay);
    if (d < 0 || !move_allowed(grid, rule, ax, ay, d)) return static_cast<std::ptrdiff_t>(i - 1);
  }
  return -1;
}

// Chronological loop erasure: when a cell comes back, the segment between its two visits is cut
// out (the thesis's deletion of repeated cells). The result visits each cell once.
//
// Computed the equivalent way (Lawler): keep the first cell, jump past its last visit, keep the
// cell there, and so on. The last visits come from an open-addressing table of the path's
// cells (detail/cell_positions.hpp, 16 bytes a path cell): on a large map the GA's walks run to
// tens of thousands of cells, where sorting them took a quarter of a GA run and a node-based hash
// map costs several times the memory.
inline Path erase_loops(const Path& path) {
  detail::CellPositions last(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) last.last(path[i], static_cast<std::uint32_t>(i));
  Path out;
  for (std::size_t i = 0; i < path.size(); i = last.find(path[i]) + std::size_t{1}) out.push_back(path[i]);
  return out;
}

}  // namespace acoga
