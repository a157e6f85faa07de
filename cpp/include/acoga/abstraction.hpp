// The grid's cluster abstraction, as HPA* builds it (Botea, Mueller and Schaeffer 2004):
// square clusters of `cluster` cells a side (at most 16, so that every exact search it makes
// stays within a 16 x 16 window), their entrances, and a graph whose nodes are the entrance
// cells. A planner may choose a corridor on it (algorithms/corridor.hpp) and refine the
// corridor on the grid (abstract_query.hpp).
//
// Entrances: along each border between two side-adjacent clusters, every maximal run of cell
// pairs free on both sides gives one pair in its middle (the two middle pairs of a run of even
// length, so that the mirror image of a map has the mirrored entrances) or, from 6 pairs on, one
// pair at each end. A diagonal move across a border whose two cells beside it are both blocked
// (only the `always` rule allows one) is an entrance of its own: every other crossing move has
// an orthogonal pair next to it through which the same two cells connect, so the abstract graph
// connects exactly the entrances the grid connects (tests/cpp/test_abstraction.cpp).
//
// Edges: an entrance pair's two cells, one legal move apart (its cost); and between two
// entrance cells of one cluster, the length of a shortest path between them that stays in the
// cluster (detail::BoxSearch), when there is one. The paths are not kept: a refinement draws
// them again, which costs one search in a 16 x 16 box per leg.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "acoga/detail/box_search.hpp"
#include "acoga/error.hpp"
#include "acoga/grid.hpp"
#include "acoga/moves.hpp"

namespace acoga {

struct AbstractEdge {
  std::int32_t to;
  double cost;
};

class Abstraction {
 public:
  static constexpr int max_cluster = 16;
  static constexpr int long_run = 6;  // a run this long gets an entrance at each end (HPA*'s choice)

  Abstraction(const Grid& grid, const MoveTable& moves, int cluster)
      : width_(grid.width()), height_(grid.height()), cluster_(cluster),
        ox_(centring(grid.width(), cluster)), oy_(centring(grid.height(), cluster)),
        across_((grid.width() + ox_ + cluster - 1) / cluster), down_((grid.height() + oy_ + cluster - 1) / cluster) {
    if (cluster < 2 || cluster > max_cluster)
      throw InvalidArgument("cluster size " + std::to_string(cluster) + " is outside [2, 16]");
    std::vector<std::pair<Cell, Cell>> pairs;  // entrance pairs, each once
    find_entrances(grid, pairs);
    find_diagonal_entrances(grid, moves, pairs);
    for (const auto& [a, b] : pairs) cells_.push_back(a), cells_.push_back(b);
    // Nodes in order of cluster, then cell: a cluster's nodes are consecutive.
    std::sort(cells_.begin(), cells_.end(), [&](Cell a, Cell b) {
      const int ca = cluster_of(grid, a), cb = cluster_of(grid, b);
      return ca != cb ? ca < cb : a < b;
    });
    cells_.erase(std::unique(cells_.begin(), cells_.end()), cells_.end());
    cluster_first_.assign(static_cast<std::size_t>(cluster_count()) + 1, 0);
    for (Cell c : cells_) ++cluster_first_[static_cast<std::size_t>(cluster_of(grid, c)) + 1];
    for (std::size_t k = 1; k < cluster_first_.size(); ++k) cluster_first_[k] += cluster_first_[k - 1];

    std::vector<std::vector<AbstractEdge>> out(cells_.size());
    for (const auto& [a, b] : pairs) {
      const double cost = grid.x_of(a) != grid.x_of(b) && grid.y_of(a) != grid.y_of(b) ? sqrt2 : 1.0;
      out[static_cast<std::size_t>(node_of(grid, a))].push_back({node_of(grid, b), cost});
      out[static_cast<std::size_t>(node_of(grid, b))].push_back({node_of(grid, a), cost});
    }
    detail::BoxSearch search;
    for (int k = 0; k < cluster_count(); ++k)
      for (std::int32_t u = first_node(k); u < last_node(k); ++u) {
        search.run(grid, moves, box(k), cell(u));
        for (std::int32_t v = first_node(k); v < last_node(k); ++v)
          if (v != u && search.reached(cell(v))) out[static_cast<std::size_t>(u)].push_back({v, search.length(cell(v))});
      }
    edge_first_.assign(cells_.size() + 1, 0);
    for (std::size_t u = 0; u < out.size(); ++u) {
      std::sort(out[u].begin(), out[u].end(), [](const AbstractEdge& x, const AbstractEdge& y) { return x.to < y.to; });
      edge_first_[u + 1] = edge_first_[u] + out[u].size();
      edges_.insert(edges_.end(), out[u].begin(), out[u].end());
    }
  }

  int cluster() const noexcept { return cluster_; }
  int across() const noexcept { return across_; }  // clusters in a row
  int down() const noexcept { return down_; }      // rows of clusters
  int cluster_count() const noexcept { return across_ * down_; }
  int cluster_of(const Grid& grid, Cell c) const noexcept {
    return (grid.y_of(c) + oy_) / cluster_ * across_ + (grid.x_of(c) + ox_) / cluster_;
  }
  detail::Box box(int k) const noexcept {
    const int x0 = k % across_ * cluster_ - ox_, y0 = k / across_ * cluster_ - oy_;
    return {std::max(x0, 0), std::max(y0, 0), std::min(width_, x0 + cluster_) - 1, std::min(height_, y0 + cluster_) - 1};
  }

  std::int32_t node_count() const noexcept { return static_cast<std::int32_t>(cells_.size()); }
  Cell cell(std::int32_t node) const noexcept { return cells_[static_cast<std::size_t>(node)]; }
  // The node at cell c, or -1 when c is no entrance.
  std::int32_t node_of(const Grid& grid, Cell c) const noexcept {
    const int k = cluster_of(grid, c);
    const auto first = cells_.begin() + first_node(k), last = cells_.begin() + last_node(k);
    const auto it = std::lower_bound(first, last, c);
    return it != last && *it == c ? static_cast<std::int32_t>(it - cells_.begin()) : -1;
  }
  // The nodes of cluster k are [first_node(k), last_node(k)).
  std::int32_t first_node(int k) const noexcept { return cluster_first_[static_cast<std::size_t>(k)]; }
  std::int32_t last_node(int k) const noexcept { return cluster_first_[static_cast<std::size_t>(k) + 1]; }

  // Edges out of a node (every edge is there both ways); edge ids run from 0 to edge_count().
  std::size_t edge_count() const noexcept { return edges_.size(); }
  std::size_t first_edge(std::int32_t u) const noexcept { return edge_first_[static_cast<std::size_t>(u)]; }
  std::size_t last_edge(std::int32_t u) const noexcept { return edge_first_[static_cast<std::size_t>(u) + 1]; }
  const AbstractEdge& edge(std::size_t e) const noexcept { return edges_[e]; }

  std::size_t bytes() const noexcept {
    return sizeof(*this) + cells_.capacity() * sizeof(Cell) + cluster_first_.capacity() * sizeof(std::int32_t) +
           edge_first_.capacity() * sizeof(std::size_t) + edges_.capacity() * sizeof(AbstractEdge);
  }

 private:
  // The runs of free pairs along one border between side-adjacent clusters, `pair(i)` the two
  // cells at step i of `length`.
  template <class Pair>
  void entrances_on_border(const Grid& grid, int length, Pair&& pair, std::vector<std::pair<Cell, Cell>>& out) const {
    for (int i = 0; i < length;) {
      const auto free_at = [&](int j) {
        const auto [a, b] = pair(j);
        return grid.free(a) && grid.free(b);
      };
      if (!free_at(i)) {
        ++i;
        continue;
      }
      int j = i;
      while (j + 1 < length && free_at(j + 1)) ++j;
      const int run = j - i + 1;
      if (run >= long_run) {
        out.push_back(pair(i)), out.push_back(pair(j));
      } else {
        out.push_back(pair(i + (run - 1) / 2));
        if (run % 2 == 0) out.push_back(pair(i + run / 2));
      }
      i = j + 1;
    }
  }

  void find_entrances(const Grid& grid, std::vector<std::pair<Cell, Cell>>& out) const {
    for (int k = 0; k < cluster_count(); ++k) {
      const detail::Box b = box(k);
      if (b.x1 + 1 < grid.width())  // the border to the east
        entrances_on_border(grid, b.height(), [&](int i) {
          return std::pair<Cell, Cell>{grid.index(b.x1, b.y0 + i), grid.index(b.x1 + 1, b.y0 + i)};
        }, out);
      if (b.y1 + 1 < grid.height())  // the border to the north (y up)
        entrances_on_border(grid, b.width(), [&](int i) {
          return std::pair<Cell, Cell>{grid.index(b.x0 + i, b.y1), grid.index(b.x0 + i, b.y1 + 1)};
        }, out);
    }
  }

  void find_diagonal_entrances(const Grid& grid, const MoveTable& moves, std::vector<std::pair<Cell, Cell>>& out) const {
    for (Cell c = 0; c < grid.size(); ++c)
      for (int d : {1, 7}) {  // NE and SE: each diagonal pair once, from its western cell
        if (!moves.allows(c, d)) continue;
        const Cell nb = moves.neighbor(c, d);
        const int x = grid.x_of(c), y = grid.y_of(c), dy = direction_dy[static_cast<std::size_t>(d)];
        if (cluster_of(grid, c) == cluster_of(grid, nb)) continue;
        if (grid.blocked_at(x + 1, y) && grid.blocked_at(x, y + dy)) out.push_back({c, nb});
      }
  }

  // The clusters are laid out from the map's centre, not its corner: a side that is no multiple
  // of `cluster` leaves part clusters at both ends, as wide as each other when the remainder
  // allows (an even side), so the mirrored or rotated map has the mirrored or rotated clusters
  // and a planner's corridor does not depend on the map's orientation (tests/python/
  // test_symmetry.py). On an odd side the two ends differ by one cell.
  static int centring(int side, int cluster) noexcept {
    const int rest = side % cluster;
    return rest == 0 ? 0 : (cluster - rest) / 2;
  }

  int width_, height_, cluster_, ox_, oy_, across_, down_;
  std::vector<Cell> cells_;                  // node -> cell
  std::vector<std::int32_t> cluster_first_;  // cluster -> its first node
  std::vector<std::size_t> edge_first_;      // node -> its first edge
  std::vector<AbstractEdge> edges_;
};

// The grid's abstraction under a rule with clusters `cluster` cells a side, built by the first
// query that asks (and billed to it) and shared by the rest (detail::DerivedCache).
inline std::shared_ptr<const Abstraction> abstraction(const Grid& grid, DiagonalRule rule, int cluster) {
  const std::shared_ptr<const MoveTable> moves = move_table(grid, rule);  // before the cache's lock is taken
  if (cluster < 2 || cluster > Abstraction::max_cluster)
    throw InvalidArgument("cluster size " + std::to_string(cluster) + " is outside [2, 16]");
  return grid.derived().get<Abstraction>(detail::DerivedCache::abstraction, static_cast<std::size_t>(rule),
                                         static_cast<std::size_t>(cluster),
                                         [&] { return std::make_shared<const Abstraction>(grid, *moves, cluster); });
}

}  // namespace acoga
