// Relay: a local search at the colony's own scale (beyond the thesis). Tightening pulls a path
// tight within its corridor and within windows of 16 x 16 cells; where the free space is a maze
// of single cells (a map with 40 % of its cells blocked at random), a path still goes round
// obstacles tens of cells across on the wrong side, which no window reaches. A colony plans a
// short query well, so Relay hands the legs of a path (`span` moves each, overlapping by half)
// to `plan_leg` as queries of their own and splices in a leg's answer where it is shorter. What
// plans a leg is the caller's: the colonies plan it with a colony, so the search stays theirs.
//
// A pass that shortened the path by min_gain or more is followed by another, its legs shifted by
// a quarter span so that they join elsewhere, up to `passes` passes: one pass leaves much of the
// gap on the random map's long queries (bench/README.md, "Large maps", measures each).
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>

#include "acoga/path.hpp"
#include "acoga/problem.hpp"

namespace acoga::ops {

struct Relay {
  int span = 0;    // moves a leg spans; below 2: off
  int passes = 1;  // at most; a pass that shortens the path by less than min_gain is the last
  // A pass costs about as much whatever it gains; on a maze whose paths the colony already
  // finds within a fraction of a percent, more passes would cost several times the run for
  // almost nothing.
  static constexpr double min_gain = 0.01;

  // plan_leg(const Problem& leg, std::size_t moves) returns a path of the leg's query, or
  // nothing; `moves` is the leg's on the path now. True when the path changed (it is then
  // strictly shorter, valid, and from and to the same cells).
  template <class PlanLeg>
  bool operator()(const Problem& problem, Path& path, PlanLeg&& plan_leg) const {
    if (span < 2) return false;
    const std::size_t stride = static_cast<std::size_t>(span / 2), shift = std::max<std::size_t>(1, stride / 2);
    bool changed = false;
    double length = path_length(problem.grid(), path);
    for (int k = 0; k < passes; ++k) {
      if (!pass(problem, path, static_cast<std::size_t>(k) * shift % stride, stride, plan_leg)) break;
      changed = true;
      const double now = path_length(problem.grid(), path);
      if (now > (1 - min_gain) * length) break;
      length = now;
    }
    return changed;
  }

 private:
  // Legs from path[offset] on, every `stride` (span / 2) moves.
  template <class PlanLeg>
  bool pass(const Problem& problem, Path& path, std::size_t offset, std::size_t stride, PlanLeg& plan_leg) const {
    const Grid& grid = problem.grid();
    bool changed = false;
    for (std::size_t i = offset; i + 1 < path.size(); i += stride) {
      const std::size_t j = std::min(path.size() - 1, i + static_cast<std::size_t>(span));
      const bool last = j == path.size() - 1;
      if (i == 0 && last) break;  // one leg would be the query itself
      double length = 0;
      for (std::size_t k = i; k < j; ++k) length += cell_distance(grid, path[k], path[k + 1]);
      // No way between the two is shorter than their octile distance.
      const bool taut = length <= octile_distance(grid, path[i], path[j], problem.rule()) + 1e-9;
      const std::optional<Path> better = taut ? std::nullopt : plan_leg(Problem(problem, path[i], path[j]), j - i);
      if (better && path_length(grid, *better) < length - 1e-9) {
        Path spliced(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i));
        spliced.insert(spliced.end(), better->begin(), better->end());
        spliced.insert(spliced.end(), path.begin() + static_cast<std::ptrdiff_t>(j) + 1, path.end());
        path = erase_loops(spliced);  // the leg's way may meet the path outside the leg
        changed = true;
      }
      if (last) break;
    }
    return changed;
  }
};

}  // namespace acoga::ops
