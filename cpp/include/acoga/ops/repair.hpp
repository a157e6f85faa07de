// The GA's repair operators (thesis 4.1.2): deletion removes obstacle cells and loops from a
// cell sequence; insertion (the thesis's insert_grid.m) reconnects two cells that are not one
// legal move apart with a bounded walk of legal moves, and reports failure rather than return
// an invalid path.
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

// Deletion: drop the cells that are obstacles or off the map, then cut out the loop between
// the two visits of any repeated cell.
inline Path deletion(const Grid& grid, const Path& path) {
  Path kept;
  kept.reserve(path.size());
  for (Cell c : path)
    if (grid.contains(c) && grid.free(c)) kept.push_back(c);
  return erase_loops(kept);
}

// Insertion: the cells strictly between a and b on a walk of legal moves from a to b. Each
// step goes to a legal neighbour not yet on the walk, drawn among those that bring the walk
// closer to b (octile distance) when there are any, else among all; at most max_steps steps.
struct Insertion {
  int slack = 16;  // steps allowed beyond 4 x the octile distance

  std::optional<Path> operator()(const Problem& problem, Cell a, Cell b, Rng& rng) const {
    const Grid& grid = problem.grid();
    const MoveTable& moves = problem.moves();
    const auto dist = [&](Cell c) { return octile_distance(grid, c, b, problem.rule()); };
    const int max_steps = static_cast<int>(4 * dist(a)) + slack;
    Path walk;
    Cell here = a;
    for (int step = 0; step < max_steps; ++step) {
      if (here == b) return walk;
      if (moves.direction_between(here, b) >= 0) return walk;  // b is one legal move away
      Cell closer[8], any[8];
      int n_closer = 0, n_any = 0;
      const double d_here = dist(here);
      for (int d = 0; d < 8; ++d) {
        if (!moves.allows(here, d)) continue;
        const Cell nb = moves.neighbor(here, d);
        if (nb == a || std::find(walk.begin(), walk.end(), nb) != walk.end()) continue;
        any[n_any++] = nb;
        if (dist(nb) < d_here) closer[n_closer++] = nb;
      }
      if (n_any == 0) return std::nullopt;
      here = n_closer ? closer[rng.below(static_cast<std::uint64_t>(n_closer))]
                      : any[rng.below(static_cast<std::uint64_t>(n_any))];
      walk.push_back(here);
    }
    return std::nullopt;
  }
};

// Makes every consecutive pair of a cell sequence one legal move apart by insertion, then
// deletes loops. The sequence must start and end on free cells. Nothing when an insertion fails.
// `steps`, when given, counts the insertion walks' steps.
inline std::optional<Path> reconnect(const Problem& problem, const Path& cells, const Insertion& insert, Rng& rng,
                                     long long* steps = nullptr) {
  Path seq = deletion(problem.grid(), cells);
  if (seq.empty()) return std::nullopt;
  Path out;
  out.reserve(seq.size() * 2);
  out.push_back(seq.front());
  for (std::size_t i = 1; i < seq.size(); ++i) {
    if (problem.moves().direction_between(out.back(), seq[i]) < 0) {
      auto bridge = insert(problem, out.back(), seq[i], rng);
      if (!bridge) return std::nullopt;
      if (steps) *steps += static_cast<long long>(bridge->size()) + 1;
      out.insert(out.end(), bridge->begin(), bridge->end());
    }
    out.push_back(seq[i]);
  }
  return erase_loops(out);
}

}  // namespace acoga::ops
