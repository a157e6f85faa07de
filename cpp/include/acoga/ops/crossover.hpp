// Single-point crossover at a cell two paths share (thesis 4.1.2 and 4.3.2): the parts after
// the shared cell are exchanged. Start and goal are shared by every pair and do not count; two
// paths with no other cell in common are not crossed.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "acoga/detail/cell_positions.hpp"
#include "acoga/path.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

// Interior cells of `a` that `b` also passes through, in the order of `a`, with the position
// of each in a and in b.
struct SharedCell {
  Cell cell;
  std::size_t in_a, in_b;
};

// b's interior cells are looked up in a table of their positions (detail/cell_positions.hpp).
// A cell b passes twice is found at its first visit.
inline std::vector<SharedCell> shared_cells(const Path& a, const Path& b) {
  std::vector<SharedCell> out;
  if (a.size() < 3 || b.size() < 3) return out;
  detail::CellPositions in_b(b.size() - 2);
  for (std::size_t j = 1; j + 1 < b.size(); ++j) in_b.first(b[j], static_cast<std::uint32_t>(j));
  for (std::size_t i = 1; i + 1 < a.size(); ++i) {
    const std::uint32_t j = in_b.find(a[i]);
    if (j != detail::CellPositions::none) out.push_back({a[i], i, j});
  }
  return out;
}

// The sequence operation itself: a up to the shared cell then b after it, and the converse.
// Children may repeat a cell when the parents cross more than once; the deletion operator
// (erase_loops) removes such loops.
inline std::pair<Path, Path> cross_at(const Path& a, const Path& b, const SharedCell& at) {
  Path c1(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(at.in_a));
  c1.insert(c1.end(), b.begin() + static_cast<std::ptrdiff_t>(at.in_b), b.end());
  Path c2(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(at.in_b));
  c2.insert(c2.end(), a.begin() + static_cast<std::ptrdiff_t>(at.in_a), a.end());
  return {std::move(c1), std::move(c2)};
}

// Crossover at a shared interior cell drawn uniformly, loops erased; nothing when the parents
// share no interior cell. The parents have no cell twice: GA individuals and ants' paths never
// do (every operator that makes one erases loops; an ant's tabu set keeps it off its own way).
struct SinglePointCrossover {
  std::optional<std::pair<Path, Path>> operator()(const Path& a, const Path& b, Rng& rng) const {
    const auto shared = shared_cells(a, b);
    if (shared.empty()) return std::nullopt;
    const SharedCell& at = shared[static_cast<std::size_t>(rng.below(shared.size()))];
    auto children = cross_at(a, b, at);
    // Parents with no cell twice (every GA individual) give a child a loop only through a cell
    // they share in the opposite order about the crossing; paths along one corridor rarely do,
    // and then loop erasure, a table of the whole child, is skipped.
    bool first_loops = false, second_loops = false;
    for (const SharedCell& s : shared) {
      first_loops |= s.in_a < at.in_a && s.in_b > at.in_b;
      second_loops |= s.in_b < at.in_b && s.in_a > at.in_a;
    }
    if (first_loops) children.first = erase_loops(children.first);
    if (second_loops) children.second = erase_loops(children.second);
    return children;
  }
};

}  // namespace acoga::ops
