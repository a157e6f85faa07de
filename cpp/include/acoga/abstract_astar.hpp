// HPA*'s abstract search (Botea, Mueller and Schaeffer 2004): A* over a query's abstract graph
// (abstract_query.hpp) with the octile distance to the goal, a lower bound of every edge's
// length, so the first route that pops the goal is a shortest route on the graph. An exact
// solver over the whole abstraction: the exact-side competitor of the colony that chooses a
// corridor on the same graph (corridor = hpa), never a metaheuristic's guide.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "acoga/abstract_query.hpp"
#include "acoga/path.hpp"

namespace acoga {

inline std::optional<AbstractRoute> abstract_astar(const AbstractQuery& q) {
  const Grid& grid = q.problem().grid();
  const auto n = static_cast<std::size_t>(q.node_count());
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> via(n, -1);
  struct Entry {
    double f, g;
    std::int32_t node;
    // Smallest f first, then the deeper node, then the smaller index: the same on every platform.
    bool operator<(const Entry& o) const noexcept {
      if (f != o.f) return f > o.f;
      if (g != o.g) return g < o.g;
      return node > o.node;
    }
  };
  const auto h = [&](std::int32_t v) { return octile_distance(grid, q.cell(v), q.problem().goal(), q.problem().rule()); };
  std::priority_queue<Entry> open;
  g[static_cast<std::size_t>(q.start_node())] = 0;
  open.push({h(q.start_node()), 0, q.start_node()});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.g > g[static_cast<std::size_t>(e.node)]) continue;
    if (e.node == q.goal_node()) {
      AbstractRoute route;
      for (std::int32_t v = e.node; v >= 0; v = via[static_cast<std::size_t>(v)]) route.push_back(v);
      return AbstractRoute(route.rbegin(), route.rend());
    }
    q.for_each_edge(e.node, [&](std::int32_t to, double cost, std::size_t) {
      const double ng = e.g + cost;
      if (ng < g[static_cast<std::size_t>(to)]) {
        g[static_cast<std::size_t>(to)] = ng;
        via[static_cast<std::size_t>(to)] = e.node;
        open.push({ng + h(to), ng, to});
      }
    });
  }
  return std::nullopt;
}

}  // namespace acoga
