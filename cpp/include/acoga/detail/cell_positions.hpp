// CellPositions: where each cell of a path stands in it, for loop erasure and crossover. An
// open-addressing table sized to the path (twice its length, a power of two; 8 bytes a slot),
// so a lookup costs O(1) and nothing grows with the map: paths of a large map run to tens of
// thousands of cells, where sorting them cost a fifth of a GA run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "acoga/grid.hpp"

namespace acoga::detail {

class CellPositions {
 public:
  static constexpr std::uint32_t none = ~std::uint32_t{0};

  explicit CellPositions(std::size_t cells) {
    std::size_t capacity = 16;
    while (capacity < 2 * cells) capacity *= 2;
    mask_ = capacity - 1;
    slots_.assign(capacity, Slot{empty, 0});
  }

  // The position kept for cell c is the last one given (`last`) or the first (`first`).
  void last(Cell c, std::uint32_t position) { slot(c).position = position; }
  void first(Cell c, std::uint32_t position) {
    Slot& s = slot(c);
    if (s.position == none) s.position = position;
  }

  std::uint32_t find(Cell c) const noexcept {
    for (std::size_t i = hash(c);; i = (i + 1) & mask_) {
      if (slots_[i].cell == c) return slots_[i].position;
      if (slots_[i].cell == empty) return none;
    }
  }

 private:
  static constexpr Cell empty = -1;  // cells are never negative
  struct Slot {
    Cell cell;
    std::uint32_t position;
  };

  std::size_t hash(Cell c) const noexcept {
    return static_cast<std::size_t>((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c)) * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
  }
  // The slot of c, claimed (with position `none`) when c is new.
  Slot& slot(Cell c) noexcept {
    for (std::size_t i = hash(c);; i = (i + 1) & mask_) {
      if (slots_[i].cell == c) return slots_[i];
      if (slots_[i].cell == empty) {
        slots_[i] = Slot{c, none};
        return slots_[i];
      }
    }
  }

  std::size_t mask_;
  std::vector<Slot> slots_;
};

}  // namespace acoga::detail
