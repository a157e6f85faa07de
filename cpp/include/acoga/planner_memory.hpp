// What a run leaves for the next plan of a planning session (session.hpp, reuse = keep or
// local), and what the next plan takes back (Problem::warm_field, Problem::warm_paths): the
// pheromone field where it moved from its first level, the GA's population, SA's solution.
// Not part of a run's record.
#pragma once

#include <array>
#include <vector>

#include "acoga/grid.hpp"
#include "acoga/path.hpp"

namespace acoga {

// A field's cells whose values moved from tau0, with their effective values; every other cell
// reads the field's tau0. A colony covers only the cells its ants reach, so this is what the
// run learnt, at the size of what it explored.
struct SparseField {
  std::vector<Cell> cells;
  std::vector<std::array<double, 8>> values;  // values[i][d]: the move from cells[i] in direction d
  bool empty() const noexcept { return cells.empty(); }
};

struct PlannerMemory {
  bool wanted = false;      // set before the run: the planners fill the rest only then
  std::vector<Path> paths;  // the GA's final population; SA's current solution
  SparseField field;        // a colony's final field
};

}  // namespace acoga
