// The heuristic of thesis eq. 5, eta_j = C / d_jn, raised to beta once per run so that the
// transition rule only multiplies. At the goal itself d is 0; it is taken as half a cell, so
// the goal weighs more than any other candidate (2C against at most C).
//
// It is computed for every cell of the map, so on a 512 x 512 map its cost is part of every
// query's: std::pow on each cell took 5 ms there, 25 times what A* needs for a short query.
// So d comes from the exact integer dx^2 + dy^2 by one correctly rounded square root, and an
// integer beta (the default 5) is raised by multiplications, a loop the compiler vectorizes.
// Neither depends on the compiler's flags: the square root and the products round the same
// everywhere, and there is no sum to contract into a fused multiply-add.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <utility>

#include "acoga/grid.hpp"
#include "acoga/problem.hpp"

namespace acoga::detail {
// Integer exponents up to this are raised by repeated squaring, larger or fractional ones by std::pow.
inline constexpr int max_multiplied_beta = 16;

inline bool multiplied(double beta) { return beta == std::floor(beta) && beta >= 1 && beta <= max_multiplied_beta; }

// x^k by squaring, k in [1, max_multiplied_beta]: the same products in the same order for every x.
inline double integer_power(double x, int k) {
  double result = 1, base = x;
  for (; k; k >>= 1, base *= base)
    if (k & 1) result *= base;
  return result;
}
}  // namespace acoga::detail

namespace acoga::ops {

inline constexpr double goal_distance_floor = 0.5;

// The weight of one cell at squared distance d2 (an exact integer) from the goal.
inline double heuristic_weight(double d2, double C, double beta) {
  const double eta = C / std::max(std::sqrt(d2), goal_distance_floor);
  return acoga::detail::multiplied(beta) ? acoga::detail::integer_power(eta, static_cast<int>(beta)) : std::pow(eta, beta);
}

// eta^beta for every cell.
inline Eigen::VectorXd heuristic_weights(const Problem& problem, double C, double beta) {
  const Grid& grid = problem.grid();
  const int w = grid.width(), h = grid.height(), gx = grid.x_of(problem.goal()), gy = grid.y_of(problem.goal());
  Eigen::VectorXd weights(grid.size());
  double* out = weights.data();
  const bool by_products = acoga::detail::multiplied(beta);
  const int k = static_cast<int>(beta);
  for (int y = 0; y < h; ++y) {
    const double dy2 = double(y - gy) * double(y - gy);
    double* row = out + static_cast<std::ptrdiff_t>(y) * w;
    if (by_products) {
      for (int x = 0; x < w; ++x) {
        const double eta = C / std::max(std::sqrt(double(x - gx) * double(x - gx) + dy2), goal_distance_floor);
        row[x] = acoga::detail::integer_power(eta, k);
      }
    } else {
      for (int x = 0; x < w; ++x) row[x] = heuristic_weight(double(x - gx) * double(x - gx) + dy2, C, beta);
    }
  }
  return weights;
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
