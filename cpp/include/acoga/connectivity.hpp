// Which cells can reach which: the connected components of the free cells under a diagonal
// rule (every rule's moves go both ways, so reachability is symmetric). What tells a query
// without a reference A* that its goal is unreachable; it only reports, it never steers a
// planner. Labelled once a grid and rule (O(cells)), then each query is two loads.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "acoga/grid.hpp"
#include "acoga/moves.hpp"

namespace acoga {

class Components {
 public:
  Components(const Grid& grid, const MoveTable& moves) : label_(static_cast<std::size_t>(grid.size()), 0) {
    std::vector<Cell> stack;
    std::int32_t next = 0;
    for (Cell seed = 0; seed < grid.size(); ++seed) {
      if (grid.blocked(seed) || label_[static_cast<std::size_t>(seed)]) continue;
      label_[static_cast<std::size_t>(seed)] = ++next;
      stack.push_back(seed);
      while (!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        for (unsigned m = moves.mask(c); m; m &= m - 1) {
          const Cell nb = moves.neighbor(c, lowest_direction(m));
          if (!label_[static_cast<std::size_t>(nb)]) label_[static_cast<std::size_t>(nb)] = next, stack.push_back(nb);
        }
      }
    }
    count_ = next;
  }

  // 0 for a blocked cell, else 1 to count(), the same for cells that reach each other.
  std::int32_t label(Cell c) const noexcept { return label_[static_cast<std::size_t>(c)]; }
  std::int32_t count() const noexcept { return count_; }
  // Whether b can be reached from a (both free).
  bool connected(Cell a, Cell b) const noexcept { return label(a) != 0 && label(a) == label(b); }

 private:
  std::vector<std::int32_t> label_;
  std::int32_t count_ = 0;
};

// The grid's components under a rule, labelled by the first query that asks and shared by the
// rest; dropped when the grid changes (detail::DerivedCache).
inline std::shared_ptr<const Components> components(const Grid& grid, DiagonalRule rule) {
  const std::shared_ptr<const MoveTable> moves = move_table(grid, rule);  // before the cache's lock is taken
  return grid.derived().get<Components>(detail::DerivedCache::components, static_cast<std::size_t>(rule),
                                        [&] { return std::make_shared<const Components>(grid, *moves); });
}

}  // namespace acoga
