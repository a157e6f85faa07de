// The ants of one colony and their solution construction (thesis 3.2.2, Steps 1 to 6): all ants
// start at the start cell and move in synchronous steps; an ant that reaches the goal stops;
// after every step a callback sees the moves just made (the local pheromone update). An ant
// with no legal candidate is in a dead end, where the policy drops it or steps it back.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <utility>
#include <vector>

#include "acoga/params.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/transition.hpp"
#include "acoga/ops/visited.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

struct Ant {
  Path path;
  double length = 0;     // orthogonal + diagonal * sqrt 2, exact for equal move counts
  int orthogonal = 0, diagonal = 0;
  bool arrived = false;
  bool active = false;
  VisitedSet tabu;
};

// What one round of construction produced.
struct Construction {
  std::vector<int> arrived;  // indices of the ants that reached the goal, in ant order
  int best = -1;             // the shortest of them (the first on ties)
  double best_length = std::numeric_limits<double>::infinity();
  double mean_length = std::numeric_limits<double>::quiet_NaN();
};

struct Move {
  Cell cell;
  int direction;
};

class Colony {
 public:
  Colony(const Problem& problem, int ants) : problem_(&problem) {
    ants_.resize(static_cast<std::size_t>(ants));
    for (auto& a : ants_) a.tabu = VisitedSet(problem.grid().size());
    step_moves_.reserve(static_cast<std::size_t>(ants));
  }

  int size() const noexcept { return static_cast<int>(ants_.size()); }
  const Ant& ant(int k) const noexcept { return ants_[static_cast<std::size_t>(k)]; }

  // `after_step(const std::vector<Move>&)` runs after every synchronous step.
  template <class AfterStep>
  Construction construct(const TransitionRule& rule, const PheromoneField& tau, const Eigen::VectorXd& eta_beta,
                         DeadEnd dead_end, Rng& rng, AfterStep&& after_step) {
    const MoveTable& moves = problem_->moves();
    const Cell start = problem_->start(), goal = problem_->goal();
    for (auto& a : ants_) {
      a.tabu.clear();
      a.path.clear();
      a.path.push_back(start);
      a.tabu.insert(start);
      a.length = 0;
      a.orthogonal = a.diagonal = 0;
      a.arrived = start == goal;
      a.active = !a.arrived;
    }
    int active = start == goal ? 0 : size();
    while (active > 0) {
      step_moves_.clear();
      for (auto& a : ants_) {
        if (!a.active) continue;
        const Cell here = a.path.back();
        std::uint8_t candidates = moves.mask(here);
        for (std::uint8_t m = candidates; m; m = static_cast<std::uint8_t>(m & (m - 1))) {
          const int d = TransitionRule::lowest_bit(m);
          if (a.tabu.contains(moves.neighbor(here, d))) candidates = static_cast<std::uint8_t>(candidates & ~(1u << d));
        }
        const int d = rule(here, candidates, tau, moves, eta_beta, rng);
        if (d < 0) {
          if (dead_end == DeadEnd::backtrack && a.path.size() > 1) {
            a.path.pop_back();  // the dead end stays tabu, so it is not entered again
            const int back = moves.direction_between(a.path.back(), here);
            (is_diagonal(back) ? a.diagonal : a.orthogonal) -= 1;
          } else {
            a.active = false;
            --active;
          }
          continue;
        }
        const Cell next = moves.neighbor(here, d);
        a.path.push_back(next);
        a.tabu.insert(next);
        (is_diagonal(d) ? a.diagonal : a.orthogonal) += 1;
        step_moves_.push_back({here, d});
        if (next == goal) {
          a.length = a.orthogonal + a.diagonal * sqrt2;
          a.arrived = true;
          a.active = false;
          --active;
        }
      }
      if (!step_moves_.empty()) after_step(step_moves_);
    }
    return summarize();
  }

  // Applies `improve(Path&)` to every arrived ant's path and summarizes again.
  template <class Improve>
  Construction refine(const Construction& c, Improve&& improve) {
    for (int k : c.arrived) {
      Ant& a = ants_[static_cast<std::size_t>(k)];
      if (improve(a.path)) a.length = path_length(problem_->grid(), a.path);
    }
    return summarize();
  }

 private:
  Construction summarize() const {
    Construction c;
    double total = 0;
    for (int k = 0; k < size(); ++k) {
      const Ant& a = ant(k);
      if (!a.arrived) continue;
      c.arrived.push_back(k);
      total += a.length;
      if (a.length < c.best_length) c.best_length = a.length, c.best = k;
    }
    if (!c.arrived.empty()) c.mean_length = total / double(c.arrived.size());
    return c;
  }

  const Problem* problem_;
  std::vector<Ant> ants_;
  std::vector<Move> step_moves_;
};

}  // namespace acoga::ops
