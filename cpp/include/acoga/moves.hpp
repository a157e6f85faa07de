// Legal moves under one diagonal rule, precomputed per cell: one byte each, bit d set when
// direction d leads to a free cell the rule allows. "Where may I go from here" is then one load
// and no bounds checks in the planners' inner loops.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "acoga/diagonal_rule.hpp"
#include "acoga/direction.hpp"
#include "acoga/grid.hpp"

namespace acoga {

// Whether a robot on the free cell (x, y) may move in direction d under the rule: the cell it
// enters is on the map and free, and a diagonal passes the two cells beside it as the rule allows.
// The one statement of the rule; the move table caches it for every cell.
inline bool move_allowed(const Grid& grid, DiagonalRule rule, int x, int y, int d) noexcept {
  const int dx = direction_dx[d], dy = direction_dy[d];
  if (grid.blocked_at(x + dx, y + dy)) return false;
  if (!is_diagonal(d)) return true;
  return diagonal_allowed(rule, int(grid.blocked_at(x + dx, y)) + int(grid.blocked_at(x, y + dy)));
}

class MoveTable {
 public:
  MoveTable(const Grid& grid, DiagonalRule rule) : rule_(rule), width_(grid.width()) {
    mask_.assign(static_cast<std::size_t>(grid.size()), 0);
    for (int d = 0; d < direction_count; ++d) offset_[d] = direction_dx[d] + direction_dy[d] * width_;
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) mask_[static_cast<std::size_t>(grid.index(x, y))] = mask_at(grid, x, y);
  }

  // After cell (x, y) of `grid` changed: the masks it enters, its own and its 8 neighbours' (a
  // diagonal between two of its neighbours passes beside it). A table the grid's cache shares
  // (move_table) is never refreshed: the grid's change drops it.
  void refresh_around(const Grid& grid, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (grid.contains(x + dx, y + dy))
          mask_[static_cast<std::size_t>(grid.index(x + dx, y + dy))] = mask_at(grid, x + dx, y + dy);
  }

  DiagonalRule rule() const noexcept { return rule_; }
  std::uint8_t mask(Cell c) const noexcept { return mask_[static_cast<std::size_t>(c)]; }
  bool allows(Cell c, int d) const noexcept { return (mask(c) >> d) & 1u; }
  // Only meaningful when allows(c, d).
  Cell neighbor(Cell c, int d) const noexcept { return c + offset_[d]; }
  const std::uint8_t* masks() const noexcept { return mask_.data(); }
  const Cell* offsets() const noexcept { return offset_.data(); }  // neighbor(c, d) = c + offsets()[d]
  int degree(Cell c) const noexcept { return popcount(mask(c)); }

  // The direction leading from a to b when that is a legal move, else -1. Two legal moves
  // from one cell never lead to the same cell, so comparing offsets finds it, with no division.
  int direction_between(Cell a, Cell b) const noexcept {
    const Cell delta = b - a;
    for (unsigned m = mask(a); m; m &= m - 1)
      if (offset_[lowest_direction(m)] == delta) return lowest_direction(m);
    return -1;
  }

  static int popcount(std::uint8_t m) noexcept { return direction_count_in(m); }

 private:
  std::uint8_t mask_at(const Grid& grid, int x, int y) const {
    if (grid.blocked(grid.index(x, y))) return 0;
    std::uint8_t m = 0;
    for (int d = 0; d < direction_count; ++d)
      if (move_allowed(grid, rule_, x, y, d)) m = static_cast<std::uint8_t>(m | (1u << d));
    return m;
  }

  DiagonalRule rule_;
  int width_;
  std::array<Cell, 8> offset_{};
  std::vector<std::uint8_t> mask_;
};

// The grid's move table under a rule, built by the first query that asks and shared by the
// rest (detail::DerivedCache).
inline std::shared_ptr<const MoveTable> move_table(const Grid& grid, DiagonalRule rule) {
  return grid.derived().get<MoveTable>(detail::DerivedCache::moves, static_cast<std::size_t>(rule),
                                       [&] { return std::make_shared<const MoveTable>(grid, rule); });
}

// After the cells `changed` of `grid` changed (which dropped the grid's derived data): `before`,
// the grid's move table under `rule` as it was, patched around each changed cell and put back
// in the grid's cache, so that the next query pays for a few neighbourhoods, not a table.
inline void patch_move_table(const Grid& grid, DiagonalRule rule, const MoveTable& before,
                             const std::vector<Cell>& changed) {
  auto table = std::make_shared<MoveTable>(before);
  for (Cell c : changed) table->refresh_around(grid, grid.x_of(c), grid.y_of(c));
  grid.derived().put<MoveTable>(detail::DerivedCache::moves, static_cast<std::size_t>(rule), std::move(table));
}

}  // namespace acoga
