// Polish: a local search beyond the thesis that makes a path exact within small windows. Along
// the path, each stretch whose cells fit in a `window` x `window` box is replaced by a shortest
// path between its ends inside that box, when that is strictly shorter; the windows overlap by
// half. It straightens what string pulling (ops/taut.hpp) cannot: paths through cluttered
// space, where no long straight segment is free. The colony or the GA still chooses the
// corridor; no search ever looks beyond one window (at most 16 x 16 cells).
//
// Among the shortest paths in a window one is drawn uniformly at random (counting them, then
// walking back from the end), so that no direction is preferred and a mirrored map gives the
// mirrored answers. Costs are integers, 985 an orthogonal move and 1393 a diagonal (1393 / 985
// is within 4e-7 of sqrt 2): equal move counts tie exactly, and no two different counts within
// a window are misordered.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

class Polish {
 public:
  static constexpr int max_window = 16;
  int window = 8;

  // Returns true when the path changed; the result is valid under the problem's rule, starts
  // and ends where the path did and is strictly shorter.
  bool operator()(const Problem& problem, Path& path, Rng& rng) {
    if (path.size() < 3 || window < 2) return false;
    const Grid& grid = problem.grid();
    bool changed = false;
    for (std::size_t i = 0; i + 2 < path.size();) {
      // The longest stretch from i whose cells fit in a window.
      int x0 = grid.x_of(path[i]), x1 = x0, y0 = grid.y_of(path[i]), y1 = y0;
      std::size_t j = i;
      while (j + 1 < path.size()) {
        const int x = grid.x_of(path[j + 1]), y = grid.y_of(path[j + 1]);
        if (std::max(x1, x) - std::min(x0, x) >= window || std::max(y1, y) - std::min(y0, y) >= window) break;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        ++j;
      }
      if (j < i + 2) {
        ++i;
        continue;
      }
      // The box: the stretch's bounds widened by the same margin on every side.
      const int margin = (window - 1 - std::max(x1 - x0, y1 - y0)) / 2;
      const Box box{std::max(0, x0 - margin), std::max(0, y0 - margin), std::min(grid.width() - 1, x1 + margin),
                    std::min(grid.height() - 1, y1 + margin)};
      std::size_t end = j;
      if (shortest_in_box(problem, box, path[i], path[j], cost_of(problem, path, i, j), rng)) {
        // found_ runs from path[i] to path[j], both included; a loop (path[i] == path[j]) gives one cell.
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i) + 1, path.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        path.insert(path.begin() + static_cast<std::ptrdiff_t>(i) + 1, found_.begin() + 1, found_.end());
        end = i + found_.size() - 1;
        changed = true;
      }
      i += std::max<std::size_t>(1, (end - i) / 2);
    }
    if (changed) path = erase_loops(path);  // a window's path may touch the path elsewhere
    return changed;
  }

 private:
  static constexpr std::int64_t orthogonal = 985, diagonal = 1393;
  static constexpr std::int64_t unreached = std::numeric_limits<std::int64_t>::max();
  struct Box {
    int x0, y0, x1, y1;  // inclusive
  };

  static std::int64_t move_cost(int d) { return is_diagonal(d) ? diagonal : orthogonal; }

  static std::int64_t cost_of(const Problem& problem, const Path& path, std::size_t i, std::size_t j) {
    std::int64_t c = 0;
    for (std::size_t k = i; k < j; ++k) c += move_cost(problem.moves().direction_between(path[k], path[k + 1]));
    return c;
  }

  // A uniformly drawn shortest path from a to b within the box into found_, when one is shorter
  // than `bound`.
  bool shortest_in_box(const Problem& problem, const Box& box, Cell a, Cell b, std::int64_t bound, Rng& rng) {
    const Grid& grid = problem.grid();
    const MoveTable& moves = problem.moves();
    // The search runs on the box's own indices (row by row, as the map's: the queue's order is
    // the same), each neighbour's found from its direction with no division.
    const int w = box.x1 - box.x0 + 1, h = box.y1 - box.y0 + 1;
    const Cell origin = grid.index(box.x0, box.y0);
    const int stride = grid.width();
    const auto cell_at = [&](int lx, int ly) { return origin + static_cast<Cell>(ly * stride + lx); };
    const int la = (grid.x_of(a) - box.x0) + (grid.y_of(a) - box.y0) * w;
    const int lb = (grid.x_of(b) - box.x0) + (grid.y_of(b) - box.y0) * w;
    // The cell beside (lx, ly) in direction d, at (x, y) in the box's coordinates: whether it is in the box.
    const auto beside = [&](int lx, int ly, int d, int& x, int& y) {
      x = lx + direction_dx[static_cast<std::size_t>(d)], y = ly + direction_dy[static_cast<std::size_t>(d)];
      return x >= 0 && x < w && y >= 0 && y < h;
    };
    // Octile distance to b in these costs: a lower bound of every way there, under every rule.
    const int bx = lb % w, by = lb / w;
    const auto to_b = [&](int x, int y) {
      const std::int64_t dx = std::abs(x - bx), dy = std::abs(y - by);
      return std::min(dx, dy) * diagonal + (std::max(dx, dy) - std::min(dx, dy)) * orthogonal;
    };
    // A stretch as short as that cannot be bettered; and a cell from which b cannot be reached
    // under the bound lies on no way shorter than it, so it is not searched from. Neither changes
    // what is found (the cells left are searched in the same order) nor draws anything.
    if (to_b(la % w, la / w) >= bound) return false;
    dist_.assign(static_cast<std::size_t>(w * h), unreached);
    count_.assign(static_cast<std::size_t>(w * h), 0);
    using Entry = std::pair<std::int64_t, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    dist_[static_cast<std::size_t>(la)] = 0;
    count_[static_cast<std::size_t>(la)] = 1;
    open.push({0, la});
    while (!open.empty()) {
      const auto [g, lu] = open.top();
      open.pop();
      const auto iu = static_cast<std::size_t>(lu);
      if (g > dist_[iu]) continue;
      if (lu == lb || g >= bound) break;
      const int ux = lu % w, uy = lu / w;
      for (unsigned m = moves.mask(cell_at(ux, uy)); m; m &= m - 1) {
        const int d = lowest_direction(m);
        int x, y;
        if (!beside(ux, uy, d, x, y)) continue;
        const std::int64_t nd = g + move_cost(d);
        if (nd + to_b(x, y) >= bound) continue;
        const int lv = x + y * w;
        const auto iv = static_cast<std::size_t>(lv);
        if (nd < dist_[iv]) {
          dist_[iv] = nd;
          count_[iv] = count_[iu];
          open.push({nd, lv});
        } else if (nd == dist_[iv]) {
          count_[iv] = std::min(count_[iv] + count_[iu], count_cap);
        }
      }
    }
    const std::int64_t length = dist_[static_cast<std::size_t>(lb)];
    if (length >= bound) return false;  // unreached too
    // Back from b: each predecessor on a shortest path, in proportion to the shortest paths
    // reaching it, which makes every shortest path from a to b equally likely.
    found_.clear();
    for (int lv = lb;;) {
      const int vx = lv % w, vy = lv / w;
      found_.push_back(cell_at(vx, vy));
      if (lv == la) break;
      const std::int64_t dv = dist_[static_cast<std::size_t>(lv)];
      int preds[8];
      std::uint64_t weights[8], total = 0;
      int k = 0;
      for (unsigned m = moves.mask(cell_at(vx, vy)); m; m &= m - 1) {  // legal moves are symmetric: v -> u legal iff u -> v
        const int d = lowest_direction(m);
        int x, y;
        if (!beside(vx, vy, d, x, y)) continue;
        const int lu = x + y * w;
        const auto iu = static_cast<std::size_t>(lu);
        if (dist_[iu] == unreached || dist_[iu] + move_cost(d) != dv) continue;
        preds[k] = lu, weights[k] = count_[iu], total += count_[iu], ++k;
      }
      std::uint64_t r = rng.below(total);
      int pick = 0;
      while (r >= weights[pick]) r -= weights[pick++];
      lv = preds[pick];
    }
    std::reverse(found_.begin(), found_.end());
    return true;
  }

  // Path counts are capped so that sums never overflow; a 16 x 16 window stays far below it.
  static constexpr std::uint64_t count_cap = std::uint64_t{1} << 60;

  // Scratch kept between calls; a Polish belongs to one run, so it is never shared between threads.
  std::vector<std::int64_t> dist_;
  std::vector<std::uint64_t> count_;
  Path found_;
};

}  // namespace acoga::ops
