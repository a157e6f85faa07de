// The heuristic of thesis eq. 5, eta_j = C / d_jn, raised to beta once per run so that the
// transition rule only multiplies. At the goal itself d is 0; it is taken as half a cell, so
// the goal weighs more than any other candidate (2C against at most C).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <utility>

#include "acoga/grid.hpp"
#include "acoga/problem.hpp"

namespace acoga::ops {

inline constexpr double goal_distance_floor = 0.5;

// eta^beta for every cell. std::pow element by element rather than Eigen's .pow(beta): with
// SSE4.1 or AVX, Eigen vectorizes pow with its own exp and log, which differ from std::pow in
// the last bits, and a run's choices would then depend on the compiler's flags.
inline Eigen::VectorXd heuristic_weights(const Problem& problem, double C, double beta) {
  return (C / problem.distance_to_goal().array().max(goal_distance_floor))
      .unaryExpr([beta](double eta) { return std::pow(eta, beta); })
      .matrix();
}

// The weights a run uses, or none at all with beta = 0: every weight is then 1, and the
// transition rule leaves the heuristic out of its products.
class Heuristic {
 public:
  static Heuristic uniform() { return Heuristic(); }
  explicit Heuristic(Eigen::VectorXd weights) : weights_(std::move(weights)), uniform_(false) {}

  bool is_uniform() const noexcept { return uniform_; }
  const double* data() const noexcept { return uniform_ ? nullptr : weights_.data(); }
  double operator[](Cell c) const noexcept { return uniform_ ? 1.0 : weights_[c]; }

 private:
  Heuristic() = default;
  Eigen::VectorXd weights_;
  bool uniform_ = true;
};

inline Heuristic make_heuristic(const Problem& problem, double C, double beta) {
  return beta == 0 ? Heuristic::uniform() : Heuristic(heuristic_weights(problem, C, beta));
}

}  // namespace acoga::ops
