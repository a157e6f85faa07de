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

// reconnect(problem, path with its cell at `i` replaced by `cell`, ...), the same path and the
// same draws, for a valid `path` with no cell twice (every GA individual) and 0 < i < size - 1.
// A mutation changes one cell, so only the two moves beside it can need insertion, and only
// the cells inserted can repeat another: when none does, nothing is erased, and the whole path
// is copied once instead of going through deletion, insertion and loop erasure.
inline std::optional<Path> reconnect_replaced(const Problem& problem, const Path& path, std::size_t i, Cell cell,
                                              const Insertion& insert, Rng& rng) {
  const std::size_t n = path.size();
  for (std::size_t k = 0; k < n; ++k)
    if (k != i && path[k] == cell) {  // deletion would cut a loop first
      return reconnect(problem, replace_cell(path, i, cell), insert, rng);
    }
  const MoveTable& moves = problem.moves();
  Path out;
  out.reserve(n + 16);
  out.assign(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i));
  const std::size_t first_new = out.size();
  const auto join = [&](Cell to) {
    if (moves.direction_between(out.back(), to) >= 0) return true;
    auto bridge = insert(problem, out.back(), to, rng);
    if (!bridge) return false;
    out.insert(out.end(), bridge->begin(), bridge->end());
    return true;
  };
  if (!join(cell)) return std::nullopt;
  out.push_back(cell);
  if (!join(path[i + 1])) return std::nullopt;
  const std::size_t end_new = out.size();
  out.insert(out.end(), path.begin() + static_cast<std::ptrdiff_t>(i) + 1, path.end());
  // A cell inserted may be one of the path's or another inserted one (an insertion's walk may
  // end on its target): then loops are erased as reconnect would.
  for (std::size_t a = first_new; a < end_new; ++a) {
    for (std::size_t b = a + 1; b < end_new; ++b)
      if (out[a] == out[b]) return erase_loops(out);
    for (std::size_t k = 0; k < n; ++k)
      if (k != i && path[k] == out[a]) return erase_loops(out);
  }
  return out;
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
