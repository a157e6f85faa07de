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
    std::vector<VisitedSet::Bit> at{visited.bit_of(problem.start())};  // path's cells as bits
    visited.insert_new(at.back());
    while (!path.empty() && path.back() != problem.goal()) {
      unsigned options = moves.mask(path.back()) & ~visited.around(at.back());
      if (options == 0) {
        path.pop_back();
        at.pop_back();
        continue;
      }
      for (auto n = rng.below(static_cast<std::uint64_t>(direction_count_in(options))); n; --n) options &= options - 1;
      const int d = lowest_direction(options);
      path.push_back(moves.neighbor(path.back(), d));
      at.push_back(visited.step(at.back(), d));
      visited.insert_new(at.back());
    }
    if (path.empty()) return std::nullopt;
    return path;
  }
};

inline std::vector<Path> initial_population(const Problem& problem, int size, Rng& rng) {
  VisitedSet visited(problem.grid().size(), problem.grid().width());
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
