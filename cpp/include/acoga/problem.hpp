// One planning query: a grid, start, goal and diagonal rule, with the grid's legal-move table
// under that rule (built once a grid and rule, moves.hpp).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "acoga/grid.hpp"
#include "acoga/moves.hpp"
#include "acoga/planner_memory.hpp"

namespace acoga {

class Problem {
 public:
  // The grid must outlive the problem; it is not copied.
  Problem(const Grid& grid, Cell start, Cell goal, DiagonalRule rule = default_diagonal_rule)
      : grid_(&grid), start_(start), goal_(goal), moves_(move_table(grid, rule)) {
    grid.require_free(start, "start");
    grid.require_free(goal, "goal");
  }
  // Another query on the same grid and rule, sharing the move table: a planner that plans legs
  // of a path as queries of their own (ops/relay.hpp) does not rebuild it for each.
  Problem(const Problem& base, Cell start, Cell goal) : Problem(base) {
    start_ = start, goal_ = goal;
    warm_ = nullptr;  // a warm start is the whole query's, not a leg's
    field_ = nullptr;
    grid_->require_free(start, "start");
    grid_->require_free(goal, "goal");
  }

  const Grid& grid() const noexcept { return *grid_; }
  Cell start() const noexcept { return start_; }
  Cell goal() const noexcept { return goal_; }
  DiagonalRule rule() const noexcept { return moves_->rule(); }
  const MoveTable& moves() const noexcept { return *moves_; }

  // Paths from start to goal that a planning session (session.hpp) hands the planner in place
  // of the corridor's (algorithms/corridor.hpp, corridor_paths): the planner takes them as it
  // takes those. They must outlive the problem; none unless set.
  const std::vector<std::vector<Cell>>* warm_paths() const noexcept { return warm_; }
  void set_warm_paths(const std::vector<std::vector<Cell>>* paths) noexcept { warm_ = paths; }
  // A field a session kept (planner_memory.hpp): a colony starts from it instead of tau0 alone.
  const SparseField* warm_field() const noexcept { return field_; }
  void set_warm_field(const SparseField* field) noexcept { field_ = field; }

 private:
  const Grid* grid_;
  Cell start_, goal_;
  std::shared_ptr<const MoveTable> moves_;
  const std::vector<std::vector<Cell>>* warm_ = nullptr;
  const SparseField* field_ = nullptr;
};

}  // namespace acoga
