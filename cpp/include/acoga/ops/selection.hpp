// Selection (thesis 4.1.2): roulette over the fitness values, and elitism as an option.
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

#include "acoga/rng.hpp"

namespace acoga::ops {

// A wheel built once from the fitness values, then spun as often as needed: individual i is
// drawn with probability f_i / sum f (the thesis's cumulative-probability example).
class RouletteWheel {
 public:
  explicit RouletteWheel(const std::vector<double>& fitness) : cumulative_(fitness.size()) {
    double total = 0;
    for (std::size_t i = 0; i < fitness.size(); ++i) cumulative_[i] = total += fitness[i];
  }

  std::size_t spin(Rng& rng) const {
    const double total = cumulative_.empty() ? 0 : cumulative_.back();
    if (!(total > 0)) return static_cast<std::size_t>(rng.below(cumulative_.size()));
    const double r = rng.uniform() * total;
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), r);
    return std::min(static_cast<std::size_t>(it - cumulative_.begin()), cumulative_.size() - 1);
  }

 private:
  std::vector<double> cumulative_;
};

// The indices of the k fittest, fittest first; ties keep the lower index first.
inline std::vector<std::size_t> fittest(const std::vector<double>& fitness, std::size_t k) {
  std::vector<std::size_t> idx(fitness.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  k = std::min(k, idx.size());
  std::partial_sort(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(k), idx.end(),
                    [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b] || (fitness[a] == fitness[b] && a < b); });
  idx.resize(k);
  return idx;
}

}  // namespace acoga::ops
