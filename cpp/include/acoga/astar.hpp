// The exact optimum c* that the thesis's performance indexes compare against: A* with the
// octile heuristic (Manhattan when diagonals are never allowed), both consistent for unit and
// sqrt 2 step costs, so the first time the goal is popped its cost is optimal.
#pragma once

#include <algorithm>
#include <limits>
#include <queue>
#include <vector>

#include "acoga/detail/zeroed_buffer.hpp"
#include "acoga/grid.hpp"
#include "acoga/moves.hpp"
#include "acoga/path.hpp"

namespace acoga {

struct ShortestPath {
  double length = std::numeric_limits<double>::infinity();  // infinity when unreachable
  Path path;                                                // empty when unreachable
  long long expansions = 0;  // cells taken off the open list and expanded (or found to be the goal)
  bool reachable() const noexcept { return !path.empty(); }
};

inline ShortestPath shortest_path(const Grid& grid, const MoveTable& moves, Cell start, Cell goal) {
  grid.require_free(start, "start");
  grid.require_free(goal, "goal");
  const auto n = static_cast<std::size_t>(grid.size());
  // Zeroed pages as they are touched (detail::ZeroedBuffer): a search costs what it reaches,
  // not the map's size. via[c] is 0 for a cell not reached yet, else its parent + 1 (the
  // start's own + 1); g[c] is meaningful once c is reached.
  detail::ZeroedBuffer<double> g(n);
  detail::ZeroedBuffer<Cell> via(n);
  auto reached = [&](Cell c) { return via[static_cast<std::size_t>(c)] != 0; };

  struct Entry {
    double f, g;
    Cell cell;
    // std::priority_queue pops the largest: smallest f first, then the deeper node, then the
    // smaller index, so that ties resolve the same way on every platform.
    bool operator<(const Entry& o) const noexcept {
      if (f != o.f) return f > o.f;
      if (g != o.g) return g < o.g;
      return cell > o.cell;
    }
  };
  std::priority_queue<Entry> open;
  long long expansions = 0;
  via[static_cast<std::size_t>(start)] = start + 1;
  open.push({octile_distance(grid, start, goal, moves.rule()), 0, start});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.g > g[static_cast<std::size_t>(e.cell)]) continue;  // stale entry
    ++expansions;
    if (e.cell == goal) {
      ShortestPath result;
      result.expansions = expansions;
      for (Cell c = goal;; c = via[static_cast<std::size_t>(c)] - 1) {
        result.path.push_back(c);
        if (c == start) break;
      }
      std::reverse(result.path.begin(), result.path.end());
      result.length = path_length(grid, result.path);  // the canonical sum every length uses
      return result;
    }
    const std::uint8_t mask = moves.mask(e.cell);
    for (int d = 0; d < direction_count; ++d) {
      if (!((mask >> d) & 1u)) continue;
      const Cell nb = moves.neighbor(e.cell, d);
      const double ng = e.g + direction_cost[d];
      if (!reached(nb) || ng < g[static_cast<std::size_t>(nb)]) {
        g[static_cast<std::size_t>(nb)] = ng;
        via[static_cast<std::size_t>(nb)] = e.cell + 1;
        open.push({ng + octile_distance(grid, nb, goal, moves.rule()), ng, nb});
      }
    }
  }
  ShortestPath none;
  none.expansions = expansions;
  return none;
}

inline ShortestPath shortest_path(const Grid& grid, Cell start, Cell goal,
                                  DiagonalRule rule = default_diagonal_rule) {
  return shortest_path(grid, *move_table(grid, rule), start, goal);
}

}  // namespace acoga
