// Taut: string pulling, a local search beyond the thesis (the role 2-opt plays for ACO on the
// travelling-salesman problem). From each cell of a path it looks ahead for the farthest later
// cell that a straight octile segment reaches by legal moves only, shorter than the stretch of
// path it replaces, and puts the segment in its place. The colony or the GA still chooses the
// corridor; this only pulls the path tight within it. No shortest-path search is involved.
//
// The segment from a to b is the 8-connected rasterisation of the line between their centres:
// max(|dx|, |dy|) steps, each one along the major axis, the minor coordinate after step k being
// round(k |minor| / steps) with halves rounded up, computed on absolute values so that mirroring
// or rotating the map mirrors or rotates the segment (no direction is preferred).
#pragma once

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "acoga/path.hpp"
#include "acoga/problem.hpp"

namespace acoga::ops {

class Taut {
 public:
  int window = 512;   // path cells looked ahead from each cell
  int patience = 48;  // failed segments in a row after which the look-ahead stops

  // Returns true when the path changed; the result is valid under the problem's rule, starts
  // and ends where the path did and is strictly shorter.
  bool operator()(const Problem& problem, Path& path) {
    const std::size_t n = path.size();
    if (n < 3) return false;
    const Grid& grid = problem.grid();
    cost_.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) cost_[i] = cost_[i - 1] + cell_distance(grid, path[i - 1], path[i]);
    out_.clear();
    out_.push_back(path[0]);
    bool changed = false;
    for (std::size_t i = 0; i + 1 < n;) {
      std::size_t to = i + 1;
      const std::size_t last = std::min(n - 1, i + static_cast<std::size_t>(window));
      int misses = 0;
      for (std::size_t j = i + 2; j <= last && misses < patience; ++j) {
        const double straight = octile_distance(grid, path[i], path[j], problem.rule());
        if (straight < cost_[j] - cost_[i] - 1e-9 && reachable(problem, path[i], path[j])) {
          to = j;
          misses = 0;
        } else {
          ++misses;
        }
      }
      if (to == i + 1) {
        out_.push_back(path[i + 1]);
      } else {
        append_segment(problem, path[i], path[to], out_);
        changed = true;
      }
      i = to;
    }
    if (!changed) return false;
    path = erase_loops(out_);  // a segment may cross the path elsewhere: cutting the loop only shortens it
    return true;
  }

 private:
  // Walks the segment from a to b, calling step(from, to) on each move; stops and returns false
  // at the first move the rule does not allow.
  template <class Step>
  static bool walk(const Problem& problem, Cell a, Cell b, Step&& step) {
    const Grid& grid = problem.grid();
    const MoveTable& moves = problem.moves();
    const int ax = grid.x_of(a), ay = grid.y_of(a);
    const int dx = grid.x_of(b) - ax, dy = grid.y_of(b) - ay;
    const int adx = std::abs(dx), ady = std::abs(dy), sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    const bool x_major = adx >= ady;
    const long long steps = std::max(adx, ady), minor = std::min(adx, ady);
    Cell here = a;
    long long prev = 0;
    for (long long k = 1; k <= steps; ++k) {
      const long long m = (2 * k * minor + steps) / (2 * steps);  // round(k minor / steps), halves up
      const int mx = x_major ? sx : (m != prev ? sx : 0);
      const int my = x_major ? (m != prev ? sy : 0) : sy;
      prev = m;
      const int d = direction_of(mx, my);
      if (!moves.allows(here, d)) return false;
      const Cell next = moves.neighbor(here, d);
      step(here, next);
      here = next;
    }
    return true;
  }

  static bool reachable(const Problem& problem, Cell a, Cell b) {
    return walk(problem, a, b, [](Cell, Cell) {});
  }

  static void append_segment(const Problem& problem, Cell a, Cell b, Path& out) {
    walk(problem, a, b, [&](Cell, Cell next) { out.push_back(next); });
  }

  // Scratch kept between calls; a Taut belongs to one run, so it is never shared between threads.
  std::vector<double> cost_;
  Path out_;
};

}  // namespace acoga::ops
