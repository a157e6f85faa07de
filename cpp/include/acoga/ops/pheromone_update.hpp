// The pheromone update models, as operator roles an ant colony is assembled with. Each has
// after_step (the moves of one synchronous step) and after_iteration (the iteration's paths).
//   AcsUpdate (the thesis, Ant Colony System): local update on every move made (eq. 6; after each
//     step, or once an iteration), global update on one best path (eq. 7, 8).
//   AntSystemUpdate: every move evaporates; every ant that arrived deposits Q / L_k.
//   MaxMinUpdate: every move evaporates; one best path deposits Q / L; the bounds hold.
#pragma once

#include <variant>
#include <vector>

#include "acoga/moves.hpp"
#include "acoga/ops/colony.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/params.hpp"

namespace acoga::ops {

// What an iteration produced, as the updates see it. `best` is the iteration's best path (ACA-GA
// may have replaced it with a shorter crossover child), null when no ant arrived.
struct IterationPaths {
  const Colony& colony;
  const Construction& construction;
  const Path* best;
  double best_length;
  const Path* best_so_far;  // null before anything arrived
  double best_so_far_length;

  const Path* reinforced(Reinforce which, double& length) const {
    if (which == Reinforce::best_so_far && best_so_far) {
      length = best_so_far_length;
      return best_so_far;
    }
    length = best_length;
    return best;
  }
};

// The distinct moves of one iteration, for local_update = iteration: a bit per move marks
// those already listed (a byte a cell), so a move many ants took is updated once.
struct TouchedMoves {
  std::vector<Move> moves;
  std::vector<std::uint8_t> seen;
  void add(const StepMoves& step, Cell cells) {
    if (seen.empty()) seen.assign(static_cast<std::size_t>(cells), 0);
    for (const Move& m : step) {
      std::uint8_t& bits = seen[m.index >> 3];
      const auto bit = static_cast<std::uint8_t>(1u << (m.index & 7));
      if (!(bits & bit)) bits |= bit, moves.push_back(m);
    }
  }
  void clear() {
    for (const Move& m : moves) seen[m.index >> 3] = 0;
    moves.clear();
  }
};

struct AcsUpdate {
  double rho, rate, Q;
  Reinforce which;
  LocalUpdate when = LocalUpdate::step;

  template <class Field>
  void after_step(Field& tau, const StepMoves& moves) {
    if (when == LocalUpdate::step) return tau.local_update(moves, rho);
    touched.add(moves, tau.cells());
  }
  template <class Field>
  void after_iteration(Field& tau, const MoveTable& moves, const IterationPaths& it) {
    if (when == LocalUpdate::iteration) {
      tau.local_update(touched.moves, rho);
      touched.clear();
    }
    double length = 0;
    if (const Path* p = it.reinforced(which, length)) tau.reinforce(moves, *p, length, rate, Q);
  }

  // Scratch, kept public so that the update stays an aggregate; an update belongs to one run, so
  // it is never shared between threads.
  TouchedMoves touched{};
};

struct AntSystemUpdate {
  double rho, Q;

  template <class Field>
  void after_step(Field&, const StepMoves&) const {}
  template <class Field>
  void after_iteration(Field& tau, const MoveTable& moves, const IterationPaths& it) const {
    tau.evaporate_all(rho);
    for (int k : it.construction.arrived) {
      const double amount = Q / it.colony.length(k);
      it.colony.for_each_move(k, [&](Cell c, int d) { tau.deposit(c, d, amount); });
    }
    // A crossover child better than every ant (ACA-GA) deposits too.
    if (it.best && it.best_length < it.construction.best_length) tau.deposit(moves, *it.best, Q / it.best_length);
  }
};

struct MaxMinUpdate {
  double rho, Q;
  Reinforce which;

  template <class Field>
  void after_step(Field&, const StepMoves&) const {}
  template <class Field>
  void after_iteration(Field& tau, const MoveTable& moves, const IterationPaths& it) const {
    tau.evaporate_all(rho);
    double length = 0;
    if (const Path* p = it.reinforced(which, length)) tau.deposit(moves, *p, Q / length);
  }
};

using PheromoneUpdate = std::variant<AcsUpdate, AntSystemUpdate, MaxMinUpdate>;

// The parameters the update models read.
struct UpdateConfig {
  PheromoneModel model = PheromoneModel::acs;
  double rho = 0.5, global_rate = 0.5, Q = 1;
  Reinforce reinforce = Reinforce::iteration_best;
  LocalUpdate local_update = LocalUpdate::step;

  static UpdateConfig of(const Params& p) noexcept {
    return {p.pheromone, p.rho, p.global_rate, p.Q, p.reinforce, p.local_update};
  }
};

inline PheromoneUpdate make_pheromone_update(const UpdateConfig& p) {
  switch (p.model) {
    case PheromoneModel::as: return AntSystemUpdate{p.rho, p.Q};
    case PheromoneModel::mmas: return MaxMinUpdate{p.rho, p.Q, p.reinforce};
    case PheromoneModel::acs: break;
  }
  return AcsUpdate{p.rho, p.global_rate, p.Q, p.reinforce, p.local_update};
}

}  // namespace acoga::ops
