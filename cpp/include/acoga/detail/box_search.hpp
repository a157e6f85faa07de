// An exact search confined to a box of at most 16 x 16 cells (a window of ops/polish.hpp, a
// cluster of the abstraction, abstraction.hpp): the distances from one cell to every cell of the box it reaches without
// leaving it, and a shortest path to any of them drawn uniformly at random, so that neither the
// order of the directions nor the way the map faces picks among equal paths.
//
// Costs are integers, 985 an orthogonal move and 1393 a diagonal (1393 / 985 is within 4e-7 of
// sqrt 2): within a box equal costs mean equal move counts (985 and 1393 are coprime), so ties
// are exact and no two different counts are misordered; the length in cells is then
// orthogonal + sqrt 2 diagonal moves, from the counts.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "acoga/direction.hpp"
#include "acoga/grid.hpp"
#include "acoga/moves.hpp"
#include "acoga/path.hpp"
#include "acoga/rng.hpp"

namespace acoga::detail {

struct Box {
  int x0, y0, x1, y1;  // inclusive
  int width() const noexcept { return x1 - x0 + 1; }
  int height() const noexcept { return y1 - y0 + 1; }
  bool contains(int x, int y) const noexcept { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

class BoxSearch {
 public:
  static constexpr std::int64_t orthogonal = 985, diagonal = 1393;
  static constexpr std::int64_t unreached = std::numeric_limits<std::int64_t>::max();
  static std::int64_t move_cost(int d) noexcept { return is_diagonal(d) ? diagonal : orthogonal; }
  // The octile distance in these costs: a lower bound of every way, under every rule.
  static std::int64_t octile(std::int64_t dx, std::int64_t dy) noexcept {
    dx = std::abs(dx), dy = std::abs(dy);
    return std::min(dx, dy) * diagonal + (std::max(dx, dy) - std::min(dx, dy)) * orthogonal;
  }

  // Every cell of `box` that `from` (free, inside it) reaches by legal moves between cells of
  // the box, with its distance and the number of shortest paths to it. With a `target` and a
  // `bound`, only what a way to the target shorter than the bound needs: the search stops at the
  // target, and passes over a cell from which the target cannot be reached under the bound
  // (neither changes the target's distance, its shortest paths' counts or what is drawn).
  void run(const Grid& grid, const MoveTable& moves, const Box& box, Cell from, Cell target = -1,
           std::int64_t bound = unreached) {
    grid_ = &grid, moves_ = &moves, box_ = box;
    const int lb = target >= 0 ? local(target) : -1;
    const int bx = lb >= 0 ? lb % box.width() : 0, by = lb >= 0 ? lb / box.width() : 0;
    const int w = box.width(), n = w * box.height();
    cost_.assign(static_cast<std::size_t>(n), unreached);
    diagonals_.assign(static_cast<std::size_t>(n), 0);
    count_.assign(static_cast<std::size_t>(n), 0);
    from_ = local(from);
    using Entry = std::pair<std::int64_t, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    cost_[static_cast<std::size_t>(from_)] = 0;
    count_[static_cast<std::size_t>(from_)] = 1;
    open.push({0, from_});
    while (!open.empty()) {
      const auto [g, lu] = open.top();
      open.pop();
      const auto iu = static_cast<std::size_t>(lu);
      if (g > cost_[iu]) continue;
      if (lu == lb || g >= bound) break;
      const int ux = lu % w, uy = lu / w;
      for (unsigned m = moves.mask(global(ux, uy)); m; m &= m - 1) {
        const int d = lowest_direction(m);
        const int x = ux + direction_dx[static_cast<std::size_t>(d)], y = uy + direction_dy[static_cast<std::size_t>(d)];
        if (x < 0 || x >= w || y < 0 || y >= box.height()) continue;
        const auto iv = static_cast<std::size_t>(x + y * w);
        const std::int64_t nd = g + move_cost(d);
        if (bound != unreached && nd + octile(x - bx, y - by) >= bound) continue;
        if (nd < cost_[iv]) {
          cost_[iv] = nd;
          diagonals_[iv] = diagonals_[iu] + (is_diagonal(d) ? 1 : 0);
          count_[iv] = count_[iu];
          open.push({nd, x + y * w});
        } else if (nd == cost_[iv]) {
          count_[iv] = std::min(count_[iv] + count_[iu], count_cap);
        }
      }
    }
  }

  bool reached(Cell c) const { return cost(c) != unreached; }
  // The distance in these costs (unreached when not reached).
  std::int64_t cost(Cell c) const { return cost_[static_cast<std::size_t>(local(c))]; }

  // The length in cells of a shortest path from the search's cell to c (reached).
  double length(Cell c) const {
    const auto i = static_cast<std::size_t>(local(c));
    const int diagonal_moves = diagonals_[i];
    const std::int64_t orthogonal_moves = (cost_[i] - diagonal * diagonal_moves) / orthogonal;
    return double(orthogonal_moves) + double(diagonal_moves) * sqrt2;
  }

  // A shortest path from the search's cell to c (reached), each drawn with equal probability,
  // appended to `out` without its first cell.
  void append_path_to(Cell c, Rng& rng, Path& out) const {
    const int w = box_.width();
    const std::size_t first = out.size();
    for (int lv = local(c); lv != from_;) {
      const int vx = lv % w, vy = lv / w;
      out.push_back(global(vx, vy));
      const std::int64_t dv = cost_[static_cast<std::size_t>(lv)];
      int preds[8];
      std::uint64_t weights[8], total = 0;
      int k = 0;
      for (unsigned m = moves_->mask(global(vx, vy)); m; m &= m - 1) {  // legal moves go both ways
        const int d = lowest_direction(m);
        const int x = vx + direction_dx[static_cast<std::size_t>(d)], y = vy + direction_dy[static_cast<std::size_t>(d)];
        if (x < 0 || x >= w || y < 0 || y >= box_.height()) continue;
        const auto iu = static_cast<std::size_t>(x + y * w);
        if (cost_[iu] == unreached || cost_[iu] + move_cost(d) != dv) continue;
        preds[k] = x + y * w, weights[k] = count_[iu], total += count_[iu], ++k;
      }
      std::uint64_t r = rng.below(total);
      int pick = 0;
      while (r >= weights[pick]) r -= weights[pick++];
      lv = preds[pick];
    }
    std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  }

  // Bytes of scratch held (for the abstraction's memory report).
  std::size_t bytes() const noexcept { return cost_.capacity() * 8 + diagonals_.capacity() * 4 + count_.capacity() * 8; }

 private:
  // Path counts are capped so that sums never overflow; a 16 x 16 box stays far below it.
  static constexpr std::uint64_t count_cap = std::uint64_t{1} << 60;

  int local(Cell c) const { return (grid_->x_of(c) - box_.x0) + (grid_->y_of(c) - box_.y0) * box_.width(); }
  Cell global(int lx, int ly) const { return grid_->index(box_.x0 + lx, box_.y0 + ly); }

  const Grid* grid_ = nullptr;
  const MoveTable* moves_ = nullptr;
  Box box_{0, 0, 0, 0};
  int from_ = 0;
  std::vector<std::int64_t> cost_;
  std::vector<int> diagonals_;
  std::vector<std::uint64_t> count_;
};

}  // namespace acoga::detail
