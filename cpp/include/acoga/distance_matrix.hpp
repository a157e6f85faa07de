// The thesis's dense DISTANCE matrix (its Definition 3), for analysis only: no planner uses it,
// since it grows as n^2. Refused beyond max_distance_matrix_cells.
#pragma once

#include <Eigen/Core>
#include <string>

#include "acoga/error.hpp"
#include "acoga/grid.hpp"
#include "acoga/path.hpp"

namespace acoga {

inline constexpr Cell max_distance_matrix_cells = 10000;

inline Eigen::MatrixXd distance_matrix(const Grid& grid) {
  const Cell n = grid.size();
  if (n > max_distance_matrix_cells)
    throw InvalidArgument("the dense distance matrix is limited to " +
                          std::to_string(max_distance_matrix_cells) + " cells (this map has " +
                          std::to_string(n) + "; it would need " +
                          std::to_string(double(n) * n * 8 / 1e9) + " GB)");
  Eigen::MatrixXd d(n, n);
  for (Cell i = 0; i < n; ++i)
    for (Cell j = 0; j < n; ++j) d(i, j) = cell_distance(grid, i, j);
  return d;
}

}  // namespace acoga
