// The heuristic of thesis eq. 5, eta_j = C / d_jn, raised to beta once per run so that the
// transition rule only multiplies. At the goal itself d is 0; it is taken as half a cell, so
// the goal weighs more than any other candidate (2C against at most C).
//
// Its cost is part of every query's: std::pow on each cell of a 512 x 512 map took 5 ms, 25
// times what A* needs for a short query. So a run computes it in bands of rows as its ants come
// near them (Heuristic::lazy), d comes from the exact integer dx^2 + dy^2 by one correctly
// rounded square root, and an integer beta (the default 5) is raised by multiplications.
// Neither depends on the compiler's flags: the square root and the products round the same
// everywhere, and there is no sum to contract into a fused multiply-add.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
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

// eta of one cell at squared distance d2 (an exact integer) from the goal, and its weight.
inline double eta_at(double d2, double C) { return C / std::max(std::sqrt(d2), goal_distance_floor); }
inline double heuristic_weight(double d2, double C, double beta) {
  const double eta = eta_at(d2, C);
  return acoga::detail::multiplied(beta) ? acoga::detail::integer_power(eta, static_cast<int>(beta)) : std::pow(eta, beta);
}

// Rows [y0, y1) of the weights, into `out` (the whole map's array). The test on beta is taken
// out of the loop, which the compiler can then vectorize.
inline void fill_heuristic_rows(double* out, const Grid& grid, Cell goal, double C, double beta, int y0, int y1) {
  const int w = grid.width(), gx = grid.x_of(goal), gy = grid.y_of(goal);
  const bool by_products = acoga::detail::multiplied(beta);
  const int k = static_cast<int>(beta);
  for (int y = y0; y < y1; ++y) {
    const double dy2 = double(y - gy) * double(y - gy);
    double* row = out + static_cast<std::ptrdiff_t>(y) * w;
    if (by_products) {
      for (int x = 0; x < w; ++x) row[x] = acoga::detail::integer_power(eta_at(double(x - gx) * double(x - gx) + dy2, C), k);
    } else {
      for (int x = 0; x < w; ++x) row[x] = std::pow(eta_at(double(x - gx) * double(x - gx) + dy2, C), beta);
    }
  }
}

// eta^beta for every cell.
inline Eigen::VectorXd heuristic_weights(const Problem& problem, double C, double beta) {
  Eigen::VectorXd weights(problem.grid().size());
  fill_heuristic_rows(weights.data(), problem.grid(), problem.goal(), C, beta, 0, problem.grid().height());
  return weights;
}

// The weights a run uses: none at all with beta = 0 (every weight is then 1, and the transition
// rule leaves the heuristic out of its products), all of them, or (lazy) rows computed as the
// ants come near them. A colony calls cover(c) for each cell it moves to, and from then on the
// weights of c's neighbours are in place: a short query on a large map computes a band of rows
// around its start and goal, not the map.
class Heuristic {
 public:
  static Heuristic uniform() { return Heuristic(); }
  explicit Heuristic(Eigen::VectorXd weights) : weights_(std::move(weights)), uniform_(false) {
    lo_ = 0, hi_ = static_cast<Cell>(weights_.size());
  }
  static Heuristic lazy(const Problem& problem, double C, double beta) {
    Heuristic h;
    h.uniform_ = false;
    h.grid_ = &problem.grid();
    h.goal_ = problem.goal();
    h.C_ = C, h.beta_ = beta;
    h.weights_.resize(problem.grid().size());  // uninitialized: pages are touched as rows are filled
    h.lo_ = h.hi_ = 0;                         // nothing covered yet
    if (problem.grid().size() <= eager_cells) h.extend_to(0, problem.grid().height());  // small: all at once
    return h;
  }

  bool is_uniform() const noexcept { return uniform_; }
  const double* data() const noexcept { return uniform_ ? nullptr : weights_.data(); }
  double operator[](Cell c) const noexcept { return uniform_ ? 1.0 : weights_[c]; }

  bool covers_all() const noexcept { return lo_ == 0 && hi_ >= static_cast<Cell>(weights_.size()); }
  // Makes the weights of c's row and the rows beside it available.
  void cover(Cell c) {
    if (c < lo_ || c >= hi_) extend(c);
  }

 private:
  Heuristic() = default;

  static constexpr Cell eager_cells = 4096;  // maps this small are computed at once

  // Grows the band of computed rows [row_lo_, row_hi_) to c's neighbours' rows and a margin.
  void extend(Cell c) {
    static constexpr int margin = 8;  // rows added beyond what is needed, so that bands grow in steps
    const int y = grid_->y_of(c);
    extend_to(std::max(0, y - 1 - margin), std::min(grid_->height(), y + 2 + margin));
  }
  void extend_to(int want_lo, int want_hi) {
    const int w = grid_->width(), h = grid_->height();
    if (row_hi_ <= row_lo_) {
      fill_heuristic_rows(weights_.data(), *grid_, goal_, C_, beta_, want_lo, want_hi);
      row_lo_ = want_lo, row_hi_ = want_hi;
    } else {
      if (want_lo < row_lo_) fill_heuristic_rows(weights_.data(), *grid_, goal_, C_, beta_, want_lo, row_lo_), row_lo_ = want_lo;
      if (want_hi > row_hi_) fill_heuristic_rows(weights_.data(), *grid_, goal_, C_, beta_, row_hi_, want_hi), row_hi_ = want_hi;
    }
    // The cells whose rows above and below are in the band (or off the map).
    lo_ = row_lo_ == 0 ? 0 : static_cast<Cell>(row_lo_ + 1) * w;
    hi_ = row_hi_ == h ? static_cast<Cell>(h) * w : static_cast<Cell>(row_hi_ - 1) * w;
  }

  Eigen::VectorXd weights_;
  bool uniform_ = true;
  // Lazy weights: what they are computed from, and which are. Uniform and full weights cover
  // every cell (lo_ 0, hi_ the map's size), so cover() never extends them.
  const Grid* grid_ = nullptr;
  Cell goal_ = 0;
  double C_ = 1, beta_ = 0;
  int row_lo_ = 0, row_hi_ = 0;
  Cell lo_ = 0, hi_ = std::numeric_limits<Cell>::max();
};

inline Heuristic make_heuristic(const Problem& problem, double C, double beta) {
  return beta == 0 ? Heuristic::uniform() : Heuristic::lazy(problem, C, beta);
}

}  // namespace acoga::ops
