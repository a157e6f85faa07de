// One change of a map that changes (a session's or D* Lite's update): cells to block and
// cells to free, checked before anything changes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "acoga/error.hpp"
#include "acoga/grid.hpp"

namespace acoga {

// Cells to block and to free in one change of the map (a session's update). A cell in both, or
// off the map, is refused before anything changes.
inline void check_change(const Grid& grid, const std::vector<Cell>& blocked, const std::vector<Cell>& freed) {
  std::vector<std::uint8_t> listed;
  auto check = [&](const std::vector<Cell>& cells, const char* what) {
    for (Cell c : cells)
      if (!grid.contains(c))
        throw InvalidArgument(std::string(what) + " cell " + std::to_string(Grid::serial_of(c)) +
                              " is off the map (serials run from 1 to " + std::to_string(grid.size()) + ")");
  };
  check(blocked, "blocked");
  check(freed, "freed");
  if (blocked.empty() || freed.empty()) return;
  listed.assign(static_cast<std::size_t>(grid.size()), 0);
  for (Cell c : blocked) listed[static_cast<std::size_t>(c)] = 1;
  for (Cell c : freed)
    if (listed[static_cast<std::size_t>(c)])
      throw InvalidArgument("cell " + std::to_string(Grid::serial_of(c)) + " (x=" + std::to_string(grid.x_of(c)) +
                            ", y=" + std::to_string(grid.y_of(c)) + ") is both blocked and freed in one update");
}

}  // namespace acoga
