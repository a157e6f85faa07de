// The heuristic of thesis eq. 5, eta_j = C / d_jn, raised to beta once per run so that the
// transition rule only multiplies. At the goal itself d is 0; it is taken as half a cell, so
// the goal weighs more than any other candidate (2C against at most C).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "acoga/problem.hpp"

namespace acoga::ops {

inline constexpr double goal_distance_floor = 0.5;

inline Eigen::VectorXd heuristic_weights(const Problem& problem, double C, double beta) {
  const Eigen::VectorXd& d = problem.distance_to_goal();
  Eigen::VectorXd w(d.size());
  for (Eigen::Index i = 0; i < d.size(); ++i)
    w[i] = beta == 0 ? 1.0 : std::pow(C / std::max(d[i], goal_distance_floor), beta);
  return w;
}

}  // namespace acoga::ops
