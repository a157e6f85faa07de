// Shortcut: a path improvement beyond the thesis. Wherever a later cell of the path is one
// legal move away from an earlier one, the cells between are cut out. Every cut replaces two or
// more steps by one, so the path gets strictly shorter and stays valid; what remains has no
// cell adjacent (by a legal move) to a cell two or more places ahead.
#pragma once

#include <unordered_map>

#include "acoga/path.hpp"
#include "acoga/problem.hpp"

namespace acoga::ops {

struct Shortcut {
  // Returns true when the path changed.
  bool operator()(const Problem& problem, Path& path) const {
    if (path.size() < 3) return false;
    const MoveTable& moves = problem.moves();
    std::unordered_map<Cell, std::size_t> position;
    position.reserve(path.size() * 2);
    for (std::size_t i = 0; i < path.size(); ++i) position.emplace(path[i], i);
    Path out;
    out.reserve(path.size());
    std::size_t i = 0;
    while (true) {
      out.push_back(path[i]);
      if (i + 1 == path.size()) break;
      std::size_t next = i + 1;
      const std::uint8_t mask = moves.mask(path[i]);
      for (int d = 0; d < 8; ++d) {
        if (!((mask >> d) & 1u)) continue;
        const auto it = position.find(moves.neighbor(path[i], d));
        if (it != position.end() && it->second > next) next = it->second;
      }
      i = next;
    }
    if (out.size() == path.size()) return false;
    path.swap(out);
    return true;
  }
};

}  // namespace acoga::ops
