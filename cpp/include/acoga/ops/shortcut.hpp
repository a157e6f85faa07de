// Shortcut: a path improvement beyond the thesis. Wherever a later cell of the path is one
// legal move away from an earlier one, the cells between are cut out. Every cut replaces two or
// more steps by one, so the path gets strictly shorter and stays valid; what remains has no
// cell adjacent (by a legal move) to a cell two or more places ahead.
#pragma once

#include <cstdint>
#include <vector>

#include "acoga/detail/zeroed_buffer.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"

namespace acoga::ops {

class Shortcut {
 public:
  // Returns true when the path changed. A cell that occurs twice counts at its first place.
  bool operator()(const Problem& problem, Path& path) {
    const std::size_t n = path.size();
    if (n < 3) return false;
    const MoveTable& moves = problem.moves();
    const std::uint8_t* const legal = moves.masks();
    const Cell* const offset = moves.offsets();
    // Every arrived ant's path goes through here each iteration, so the cells' places are kept
    // in a per-cell array (4 bytes a cell, an eighth of the pheromone field) rather than a hash
    // map: a lookup is one load, and only the path's own entries are set and reset. Place 0
    // (the start) doubles as "not on the path": no jump ever goes back to it.
    if (place_.size() != static_cast<std::size_t>(problem.grid().size()))
      place_ = acoga::detail::ZeroedBuffer<std::uint32_t>(static_cast<std::size_t>(problem.grid().size()));
    std::uint32_t* const place = place_.data();
    for (std::size_t i = 1; i < n; ++i) {
      std::uint32_t& at = place[path[i]];
      if (at == 0 && path[i] != path[0]) at = static_cast<std::uint32_t>(i);
    }
    out_.clear();
    for (std::size_t i = 0;;) {
      const Cell here = path[i];
      out_.push_back(here);
      if (i + 1 == n) break;
      std::size_t next = i + 1;
      for (unsigned m = legal[here]; m != 0; m &= m - 1) {
        const std::uint32_t at = place[here + offset[__builtin_ctz(m)]];
        if (at > next) next = at;
      }
      i = next;
    }
    for (Cell c : path) place[c] = 0;
    if (out_.size() == n) return false;
    path.swap(out_);
    return true;
  }

 private:
  // Scratch kept between calls. A Shortcut belongs to one run (the planners are made per run),
  // so it is never shared between threads.
  acoga::detail::ZeroedBuffer<std::uint32_t> place_;  // zero-filled: pages off the paths are never touched
  Path out_;
};

}  // namespace acoga::ops
