// Mutation (thesis 4.1.2): one interior cell of a path is replaced by another free cell next to
// it, and the path is reconnected through it with the insertion operator. A mutation that cannot
// be reconnected leaves the path as it was. The path must be valid with no cell twice, as every
// GA individual is (every operator that makes one erases loops).
#pragma once

#include <optional>

#include "acoga/ops/repair.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

// The sequence operation itself: the cell at `position` becomes `cell`.
inline Path replace_cell(Path path, std::size_t position, Cell cell) {
  path.at(position) = cell;
  return path;
}

struct Mutation {
  Insertion insert;

  std::optional<Path> operator()(const Problem& problem, const Path& path, Rng& rng) const {
    if (path.size() < 3) return std::nullopt;
    const Grid& grid = problem.grid();
    const std::size_t i = 1 + static_cast<std::size_t>(rng.below(path.size() - 2));
    const Cell old = path[i];
    Cell options[8];
    int n = 0;
    for (int d = 0; d < 8; ++d) {
      const int x = grid.x_of(old) + direction_dx[static_cast<std::size_t>(d)];
      const int y = grid.y_of(old) + direction_dy[static_cast<std::size_t>(d)];
      if (!grid.blocked_at(x, y)) options[n++] = grid.index(x, y);
    }
    if (n == 0) return std::nullopt;
    const Cell replacement = options[rng.below(static_cast<std::uint64_t>(n))];
    return reconnect_replaced(problem, path, i, replacement, insert, rng);
  }
};

}  // namespace acoga::ops
