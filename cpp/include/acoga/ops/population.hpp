// The GA's initial population (thesis 4.1.2, Step 2): random non-repeating walks from start to
// goal, each step to a free neighbour not yet visited, drawn uniformly. A walk that gets stuck
// steps back (the dead end stays visited), so it is a randomized depth-first search: it reaches
// the goal whenever the goal is reachable, within two steps per free cell, and never hangs.
#pragma once

#include <optional>
#include <vector>

#include "acoga/ops/visited.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

struct RandomWalk {
  // `visited` is scratch space sized for the grid, reused across walks.
  std::optional<Path> operator()(const Problem& problem, VisitedSet& visited, Rng& rng) const {
    const MoveTable& moves = problem.moves();
    visited.clear();
    Path path{problem.start()};
    visited.insert(problem.start());
    while (!path.empty() && path.back() != problem.goal()) {
      const Cell here = path.back();
      Cell options[8];
      int n = 0;
      for (int d = 0; d < 8; ++d)
        if (moves.allows(here, d) && !visited.contains(moves.neighbor(here, d))) options[n++] = moves.neighbor(here, d);
      if (n == 0) {
        path.pop_back();
        continue;
      }
      const Cell next = options[rng.below(static_cast<std::uint64_t>(n))];
      visited.insert(next);
      path.push_back(next);
    }
    if (path.empty()) return std::nullopt;
    return path;
  }
};

inline std::vector<Path> initial_population(const Problem& problem, int size, Rng& rng) {
  VisitedSet visited(problem.grid().size());
  std::vector<Path> population;
  population.reserve(static_cast<std::size_t>(size));
  const RandomWalk walk;
  for (int i = 0; i < size; ++i) {
    auto p = walk(problem, visited, rng);
    if (!p) break;  // unreachable: no walk will do better
    population.push_back(std::move(*p));
  }
  return population;
}

}  // namespace acoga::ops
