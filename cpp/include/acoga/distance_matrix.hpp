// The thesis's dense DISTANCE matrix (its Definition 3), for analysis only: no planner uses it,
// since it grows as n^2. Refused beyond max_distance_matrix_cells.
#pragma once

#include <Eigen/Core>
#include <cmath>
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
  // cell_distance as one expression: (i, j) from cell i's and cell j's coordinates. Its special
  // case for neighbours (1 or sqrt 2) is what std::hypot gives there too (tested).
  const Eigen::ArrayXi index = Eigen::ArrayXi::LinSpaced(n, 0, n - 1);
  const Eigen::ArrayXd x = (index - index / grid.width() * grid.width()).cast<double>();
  const Eigen::ArrayXd y = (index / grid.width()).cast<double>();
  const auto dx = x.replicate(1, n) - x.transpose().replicate(n, 1);
  const auto dy = y.replicate(1, n) - y.transpose().replicate(n, 1);
  return dx.binaryExpr(dy, [](double a, double b) { return std::hypot(a, b); }).matrix();
}

}  // namespace acoga
