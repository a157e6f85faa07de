// The pseudo-random-proportional rule (thesis eq. 3 and 4): with probability q0 the candidate
// with the largest tau^alpha * eta^beta (exploitation), otherwise a draw by roulette over those
// weights (biased exploration).
//
// This runs once per ant step, so it is written for the instruction count. bind() fixes the
// pheromone, moves and heuristic once per construction as plain data, and decides at compile
// time what a step need not do: pow when alpha = 1, the heuristic when beta = 0, scaling and
// bounding the pheromone while the field is exact (ACS). A step visits only the candidate
// directions, not all eight, and draws one uniform number (and one more to break a tie): u <= q0
// exploits and needs only the largest weight; otherwise u is uniform on (q0, 1), and
// (u - q0) / (1 - q0) is the roulette's.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "acoga/moves.hpp"
#include "acoga/ops/heuristic.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

struct TransitionRule {
  double alpha = 1;
  double q0 = 0;

  // The rule bound to one pheromone field (read through `Tau`, valid while its scale stays),
  // move table and heuristic.
  template <bool AlphaIsOne, bool WithHeuristic, class Tau>
  struct Bound {
    // Plain pointers and arrays, not Eigen: a step reads a few scattered values, no expression.
    Tau tau;
    std::array<std::ptrdiff_t, 8> offset;  // neighbour = cell + offset[d]
    const double* eta_beta;                // null without a heuristic
    double alpha, q0, explore;  // explore = 1 / (1 - q0)

    // `candidates` has bit d set for each direction the ant may take (legal and not tabu).
    // Returns the chosen direction, or -1 when there is none; exploitation breaks ties between
    // equal largest weights uniformly at random.
    // `Random` has uniform() and below(n) (Rng, PairedUniform).
    template <class Random>
    [[gnu::always_inline]] int operator()(Cell c, unsigned candidates, Random& rng) const {
      if (candidates == 0) return -1;
      if ((candidates & (candidates - 1)) == 0) return lowest_direction(candidates);  // a single choice
      const double* eta = WithHeuristic ? eta_beta + c : nullptr;
      const auto row = tau.row(c);
      const auto weight = [&](unsigned d) {
        const double t = row[d];
        const double tau_alpha = AlphaIsOne ? t : std::pow(t, alpha);
        return WithHeuristic ? tau_alpha * eta[offset[d]] : tau_alpha;
      };
      const double u = rng.uniform();
      if (u <= q0) {  // exploitation needs the largest weight only
        unsigned best_set = candidates & (0u - candidates);  // the lowest candidate, as a set
        double best = weight(first(best_set));
        for (unsigned m = candidates & (candidates - 1); m; m &= m - 1) {
          const unsigned d = first(m);
          const double w = weight(d);
          if (w > best) best = w, best_set = 1u << d;
          else if (w == best) best_set |= 1u << d;
        }
        // Equal weights are common (untouched moves under beta = 0, moves mirrored about the
        // line to the goal): a tie taken by direction order would send every exploiting ant the
        // same way, east first, and make the answer depend on how the map faces.
        if (!(best > 0)) return uniform_choice(candidates, rng);  // every weight underflowed
        if (best_set & (best_set - 1)) return uniform_choice(best_set, rng);
        return static_cast<int>(first(best_set));
      }
      double w[8], total = 0;  // on the stack: at most eight candidates, a few of them set
      for (unsigned m = candidates; m; m &= m - 1) {
        const unsigned d = first(m);
        total += w[d] = weight(d);
      }
      if (!(total > 0)) return uniform_choice(candidates, rng);
      double r = (u - q0) * explore * total;
      unsigned d = first(candidates);
      for (unsigned m = candidates & (candidates - 1); m; m &= m - 1) {
        r -= w[d];
        if (r < 0) return static_cast<int>(d);
        d = first(m);
      }
      return static_cast<int>(d);  // the last candidate, also when rounding left r at or just above 0
    }

    // Starts loading what a step from c reads: its pheromone row, the heuristic's rows above and
    // below it (its own row is next to the cell the ant stands on, so already at hand).
    void prefetch(Cell c) const noexcept {
      tau.prefetch(c);
      if (WithHeuristic) {
        __builtin_prefetch(eta_beta + c + offset[2]);
        __builtin_prefetch(eta_beta + c + offset[6]);
      }
    }

    // Unsigned, so that indexing needs no sign extension.
    static unsigned first(unsigned set) noexcept { return static_cast<unsigned>(lowest_direction(set)); }
  };

  // Calls f(bound rule) with the Bound that fits: whether alpha is 1, whether there is a
  // heuristic (a uniform one weighs every move 1), whether the field is exact.
  template <class Field, class F>
  decltype(auto) bind(const Field& tau, const MoveTable& moves, const Heuristic& eta_beta, F&& f) const {
    const double explore = q0 < 1 ? 1 / (1 - q0) : 0;
    std::array<std::ptrdiff_t, 8> offset{};
    for (int d = 0; d < direction_count; ++d) offset[static_cast<std::size_t>(d)] = moves.offsets()[d];
    const auto with = [&](auto reader) {
      using Tau = decltype(reader);
      const double* eta = eta_beta.data();
      if (alpha == 1) {
        if (eta_beta.is_uniform()) return f(Bound<true, false, Tau>{reader, offset, eta, alpha, q0, explore});
        return f(Bound<true, true, Tau>{reader, offset, eta, alpha, q0, explore});
      }
      if (eta_beta.is_uniform()) return f(Bound<false, false, Tau>{reader, offset, eta, alpha, q0, explore});
      return f(Bound<false, true, Tau>{reader, offset, eta, alpha, q0, explore});
    };
    if (tau.exact()) return with(tau.exact_reader());
    return with(tau.reader());
  }

  template <class Field>
  int operator()(Cell c, std::uint8_t candidates, const Field& tau, const MoveTable& moves,
                 const Heuristic& eta_beta, Rng& rng) const {
    return bind(tau, moves, eta_beta, [&](const auto& rule) { return rule(c, candidates, rng); });
  }

 private:
  template <class Random>
  static int uniform_choice(unsigned candidates, Random& rng) {
    for (auto n = rng.below(static_cast<std::uint64_t>(direction_count_in(candidates))); n; --n) candidates &= candidates - 1;
    return lowest_direction(candidates);
  }
};

}  // namespace acoga::ops
