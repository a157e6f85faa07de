// One planning query: a grid, start, goal and diagonal rule, with what every planner derives
// from them once: the legal-move table and each cell's distance to the goal.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "acoga/grid.hpp"
#include "acoga/moves.hpp"

namespace acoga {

class Problem {
 public:
  // The grid must outlive the problem; it is not copied.
  Problem(const Grid& grid, Cell start, Cell goal, DiagonalRule rule = default_diagonal_rule)
      : grid_(&grid), start_(start), goal_(goal), moves_(grid, rule) {
    grid.require_free(start, "start");
    grid.require_free(goal, "goal");
    // Seen as W x H (column-major, index y * W + x), the distances are one expression of a
    // column of x offsets and a row of y offsets; no coordinate vector of the map's size is made.
    const int w = grid.width(), h = grid.height();
    const Eigen::ArrayXd dx = Eigen::ArrayXi::LinSpaced(w, 0, w - 1).cast<double>() - grid.x_of(goal);
    const Eigen::ArrayXd dy = Eigen::ArrayXi::LinSpaced(h, 0, h - 1).cast<double>() - grid.y_of(goal);
    distance_to_goal_.resize(grid.size());
    Eigen::Map<Eigen::ArrayXXd>(distance_to_goal_.data(), w, h) =
        dx.replicate(1, h).binaryExpr(dy.transpose().replicate(w, 1), [](double x, double y) { return std::hypot(x, y); });
  }

  const Grid& grid() const noexcept { return *grid_; }
  Cell start() const noexcept { return start_; }
  Cell goal() const noexcept { return goal_; }
  DiagonalRule rule() const noexcept { return moves_.rule(); }
  const MoveTable& moves() const noexcept { return moves_; }
  // Euclidean distance from each cell's centre to the goal's (the thesis's d_jn, eq. 5), by
  // std::hypot like cell_distance (sqrt(dx^2 + dy^2) differs from it in the last bit at times).
  const Eigen::VectorXd& distance_to_goal() const noexcept { return distance_to_goal_; }

 private:
  const Grid* grid_;
  Cell start_, goal_;
  MoveTable moves_;
  Eigen::VectorXd distance_to_goal_;
};

}  // namespace acoga
