// The pseudo-random-proportional rule (thesis eq. 3 and 4): with probability q0 the candidate
// with the largest tau^alpha * eta^beta (exploitation), otherwise a draw by roulette over those
// weights (biased exploration).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>

#include "acoga/moves.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

struct TransitionRule {
  double alpha = 1;
  double q0 = 0;

  // `candidates` has bit d set for each direction the ant may take (legal and not tabu).
  // Returns the chosen direction, or -1 when there is none. Ties go to the lower direction.
  int operator()(Cell c, std::uint8_t candidates, const PheromoneField& tau, const MoveTable& moves,
                 const Eigen::VectorXd& eta_beta, Rng& rng) const {
    if (candidates == 0) return -1;
    if ((candidates & (candidates - 1)) == 0) return lowest_bit(candidates);  // a single choice
    std::array<double, 8> w{};
    double total = 0, best = -1;
    int best_d = -1;
    for (int d = 0; d < 8; ++d) {
      if (!((candidates >> d) & 1u)) continue;
      const double t = tau.get(c, d);
      const double weight = (alpha == 1 ? t : std::pow(t, alpha)) * eta_beta[moves.neighbor(c, d)];
      w[static_cast<std::size_t>(d)] = weight;
      total += weight;
      if (weight > best) best = weight, best_d = d;
    }
    if (rng.uniform() <= q0 || !(total > 0)) {
      if (total > 0) return best_d;
      // All weights vanished (beta large, far from the goal): choose uniformly.
      return nth_bit(candidates, static_cast<int>(rng.below(static_cast<std::uint64_t>(MoveTable::popcount(candidates)))));
    }
    double r = rng.uniform() * total;
    int last = -1;
    for (int d = 0; d < 8; ++d) {
      if (!((candidates >> d) & 1u)) continue;
      last = d;
      r -= w[static_cast<std::size_t>(d)];
      if (r < 0) return d;
    }
    return last;  // rounding left r at or just above 0
  }

  static int lowest_bit(std::uint8_t m) noexcept {
    int d = 0;
    while (!((m >> d) & 1u)) ++d;
    return d;
  }
  static int nth_bit(std::uint8_t m, int n) noexcept {
    for (int d = 0; d < 8; ++d)
      if ((m >> d) & 1u) {
        if (n == 0) return d;
        --n;
      }
    return -1;
  }
};

}  // namespace acoga::ops
