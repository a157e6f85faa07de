// One query on the grid's abstraction (abstraction.hpp): the shared graph with the query's start
// and goal added as two nodes of their own, joined to the entrances of their clusters (and to
// each other when they share one) by exact searches inside the cluster, made per query. The
// shared graph is not copied: the query's few edges lie beside it. And the refinement of a route
// on this graph into a path on the grid.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "acoga/abstraction.hpp"
#include "acoga/detail/box_search.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga {

// A route: nodes of an AbstractQuery, from its start to its goal.
using AbstractRoute = std::vector<std::int32_t>;

class AbstractQuery {
 public:
  AbstractQuery(const Problem& problem, std::shared_ptr<const Abstraction> graph)
      : problem_(&problem), graph_(std::move(graph)), base_(graph_->node_count()) {
    const Grid& grid = problem.grid();
    const int ks = graph_->cluster_of(grid, problem.start()), kg = graph_->cluster_of(grid, problem.goal());
    detail::BoxSearch search;
    search.run(grid, problem.moves(), graph_->box(ks), problem.start());
    for (std::int32_t v = graph_->first_node(ks); v < graph_->last_node(ks); ++v)
      if (search.reached(graph_->cell(v))) extra_.push_back({start_node(), v, search.length(graph_->cell(v))});
    if (ks == kg && search.reached(problem.goal())) extra_.push_back({start_node(), goal_node(), search.length(problem.goal())});
    search.run(grid, problem.moves(), graph_->box(kg), problem.goal());  // moves go both ways: so do lengths
    for (std::int32_t v = graph_->first_node(kg); v < graph_->last_node(kg); ++v)
      if (search.reached(graph_->cell(v))) extra_.push_back({v, goal_node(), search.length(graph_->cell(v))});
    std::stable_sort(extra_.begin(), extra_.end(), [](const Extra& a, const Extra& b) { return a.from < b.from; });
  }

  const Problem& problem() const noexcept { return *problem_; }
  const Abstraction& graph() const noexcept { return *graph_; }
  std::int32_t node_count() const noexcept { return base_ + 2; }
  std::int32_t start_node() const noexcept { return base_; }
  std::int32_t goal_node() const noexcept { return base_ + 1; }
  std::size_t edge_count() const noexcept { return graph_->edge_count() + extra_.size(); }
  Cell cell(std::int32_t n) const noexcept {
    return n == start_node() ? problem_->start() : n == goal_node() ? problem_->goal() : graph_->cell(n);
  }

  // f(to, cost, edge id) for every edge out of n: the shared graph's (ids below its edge
  // count), then the query's own. Edges into the start are left out: no route returns there.
  template <class F>
  void for_each_edge(std::int32_t n, F&& f) const {
    if (n < base_)
      for (std::size_t e = graph_->first_edge(n); e < graph_->last_edge(n); ++e) f(graph_->edge(e).to, graph_->edge(e).cost, e);
    const auto first = std::lower_bound(extra_.begin(), extra_.end(), n, [](const Extra& x, std::int32_t v) { return x.from < v; });
    for (auto it = first; it != extra_.end() && it->from == n; ++it)
      f(it->to, it->cost, graph_->edge_count() + static_cast<std::size_t>(it - extra_.begin()));
  }

  // The route as a path on the grid: each leg inside one cluster a shortest path within it,
  // drawn uniformly among them; an entrance pair one move. Valid under the query's rule.
  Path refine(const AbstractRoute& route, Rng& rng) const {
    const Grid& grid = problem_->grid();
    Path path{cell(route.front())};
    detail::BoxSearch search;
    for (std::size_t i = 1; i < route.size(); ++i) {
      const Cell a = cell(route[i - 1]), b = cell(route[i]);
      if (a == b) continue;  // the start or goal on an entrance cell
      const int k = graph_->cluster_of(grid, a);
      if (k != graph_->cluster_of(grid, b)) {
        path.push_back(b);  // an entrance pair: one legal move
        continue;
      }
      search.run(grid, problem_->moves(), graph_->box(k), a);
      search.append_path_to(b, rng, path);
    }
    return erase_loops(path);
  }

 private:
  struct Extra {
    std::int32_t from, to;
    double cost;
  };
  const Problem* problem_;
  std::shared_ptr<const Abstraction> graph_;
  std::int32_t base_;
  std::vector<Extra> extra_;
};

}  // namespace acoga
