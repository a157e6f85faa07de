// The GA's fitness (thesis 4.1.2, eq. 1 of chapter 4): f = 1 / ((1 + 1 / sqrt(N - 1)) d), with N
// the number of cells the path passes and d its length. Shorter is fitter; of two paths of one
// length, the one with more (so shorter) steps is slightly fitter.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

namespace acoga::ops {

inline double fitness(double length, std::size_t cells) noexcept {
  // A one-cell path (start = goal) has no steps and length 0: nothing is fitter.
  if (cells < 2 || !(length > 0)) return std::numeric_limits<double>::infinity();
  return 1.0 / ((1.0 + 1.0 / std::sqrt(double(cells - 1))) * length);
}

}  // namespace acoga::ops
