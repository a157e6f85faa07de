// Polish: a local search beyond the thesis that makes a path exact within small windows. Along
// the path, each stretch whose cells fit in a `window` x `window` box is replaced by a shortest
// path between its ends inside that box, when that is strictly shorter; the windows overlap by
// half. It straightens what string pulling (ops/taut.hpp) cannot: paths through cluttered
// space, where no long straight segment is free. The colony or the GA still chooses the
// corridor; no search ever looks beyond one window (at most 16 x 16 cells).
//
// Among the shortest paths in a window one is drawn uniformly at random (counting them, then
// walking back from the end), so that no direction is preferred and a mirrored map gives the
// mirrored answers (detail::BoxSearch, whose integer costs tie equal move counts exactly).
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "acoga/detail/box_search.hpp"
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
  using Search = acoga::detail::BoxSearch;
  using Box = acoga::detail::Box;

  static std::int64_t cost_of(const Problem& problem, const Path& path, std::size_t i, std::size_t j) {
    std::int64_t c = 0;
    for (std::size_t k = i; k < j; ++k) c += Search::move_cost(problem.moves().direction_between(path[k], path[k + 1]));
    return c;
  }

  // A uniformly drawn shortest path from a to b within the box into found_, when one is shorter
  // than `bound`. A stretch whose ends are as close as that cannot be bettered, and is not searched.
  bool shortest_in_box(const Problem& problem, const Box& box, Cell a, Cell b, std::int64_t bound, Rng& rng) {
    const Grid& grid = problem.grid();
    if (Search::octile(grid.x_of(a) - grid.x_of(b), grid.y_of(a) - grid.y_of(b)) >= bound) return false;
    search_.run(grid, problem.moves(), box, a, b, bound);
    if (search_.cost(b) >= bound) return false;  // unreached too
    found_.assign(1, a);
    search_.append_path_to(b, rng, found_);
    return true;
  }

  // Scratch kept between calls; a Polish belongs to one run, so it is never shared between threads.
  Search search_;
  Path found_;
};

}  // namespace acoga::ops
