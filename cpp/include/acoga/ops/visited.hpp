// An ant's tabu list as a bitset over the cells: one bit a cell, so 40 ants on a 512 x 512 map
// hold 1.3 MB. Cleared through the list of cells it holds, so that clearing costs what the ant
// walked, not the size of the map.
#pragma once

#include <cstdint>
#include <vector>

#include "acoga/grid.hpp"

namespace acoga::ops {

class VisitedSet {
 public:
  explicit VisitedSet(Cell cells = 0) : bits_((static_cast<std::size_t>(cells) + 63) / 64, 0) {}

  bool contains(Cell c) const noexcept { return (bits_[word(c)] >> bit(c)) & 1u; }
  void insert(Cell c) {
    if (!contains(c)) {
      bits_[word(c)] |= std::uint64_t{1} << bit(c);
      members_.push_back(c);
    }
  }
  void clear() noexcept {
    for (Cell c : members_) bits_[word(c)] = 0;
    members_.clear();
  }
  std::size_t size() const noexcept { return members_.size(); }

 private:
  static std::size_t word(Cell c) noexcept { return static_cast<std::size_t>(c) >> 6; }
  static unsigned bit(Cell c) noexcept { return static_cast<unsigned>(c) & 63u; }
  std::vector<std::uint64_t> bits_;
  std::vector<Cell> members_;
};

}  // namespace acoga::ops
