// An ant's tabu list as a bitset over the cells: one bit a cell, so 40 ants on a 512 x 512 map
// hold 1.3 MB. Cleared through the list of bytes it has set, so that clearing costs what the
// ant walked, not the size of the map.
//
// The bits are laid out row by row with a margin of one cell all round and a row stride that is
// a multiple of 16 bits. Then the eight neighbours of a cell are read at once: the same bit
// offset in three words a stride apart gives three bits from each of the rows below, at and
// above it, and a table turns the nine bits into a direction set. That test is the inner loop's
// (every ant step asks which neighbours are tabu), and it costs the same for one candidate as
// for eight. A walker that keeps its position as a bit index (`Bit`) and moves it with step()
// never converts cells; bits outside the map read as not visited. The words are 16-bit so that
// writing them cannot alias anything else the inner loop holds (a byte store could, and would
// make the compiler reload every pointer after it).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "acoga/detail/zeroed_buffer.hpp"
#include "acoga/direction.hpp"
#include "acoga/grid.hpp"

namespace acoga::detail {
// Bit (3 r + k) of the index is the cell at dx = k - 1, dy = r - 1; the entry is the set of
// directions toward the cells whose bits are set.
constexpr std::array<std::uint8_t, 512> make_neighbourhood_table() {
  std::array<std::uint8_t, 512> t{};
  for (unsigned bits = 0; bits < 512; ++bits)
    for (int d = 0; d < direction_count; ++d) {
      const int k = direction_dx[static_cast<std::size_t>(d)] + 1, r = direction_dy[static_cast<std::size_t>(d)] + 1;
      if ((bits >> (3 * r + k)) & 1u) t[bits] = static_cast<std::uint8_t>(t[bits] | (1u << d));
    }
  return t;
}
inline constexpr std::array<std::uint8_t, 512> neighbourhood_directions = make_neighbourhood_table();
}  // namespace acoga::detail

namespace acoga::ops {

class VisitedSet {
 public:
  using Bit = std::size_t;  // a cell's position in the bitset

  // `width` is the grid's (0: the cells form one row).
  explicit VisitedSet(Cell cells = 0, int width = 0) : VisitedSet(cells, width, nullptr) {}
  // The same in `storage`, words_needed(cells, width) zeros that outlive the set (a colony keeps
  // all its ants' sets in one zero-filled block, whose untouched pages cost nothing).
  VisitedSet(Cell cells, int width, std::uint16_t* storage)
      : width_(width > 0 ? width : std::max<Cell>(cells, 1)),
        stride_(stride_of(width_)),
        count_(words_needed(cells, width)),
        own_(storage ? 0 : count_),
        words_(storage ? storage : own_.data()) {
    for (int d = 0; d < direction_count; ++d)
      step_[static_cast<std::size_t>(d)] = static_cast<std::ptrdiff_t>(direction_dx[static_cast<std::size_t>(d)]) +
                                           direction_dy[static_cast<std::size_t>(d)] * static_cast<std::ptrdiff_t>(stride_);
  }
  // Moves only: a copy of a set kept in shared storage would write into the original's.
  VisitedSet(VisitedSet&& o) noexcept { *this = std::move(o); }
  VisitedSet& operator=(VisitedSet&& o) noexcept {
    width_ = o.width_, stride_ = o.stride_, count_ = o.count_, step_ = o.step_;
    const bool owned = o.words_ == o.own_.data();
    own_ = std::move(o.own_);
    words_ = owned ? own_.data() : o.words_;
    dirty_ = std::move(o.dirty_);
    unlisted_ = o.unlisted_;
    o.words_ = nullptr;
    return *this;
  }

  static std::size_t words_needed(Cell cells, int width) {
    const Cell w = width > 0 ? width : std::max<Cell>(cells, 1);
    return stride_of(w) / 16 * (static_cast<std::size_t>((cells + w - 1) / w) + 2) + 2;
  }

  Bit bit_of(Cell c) const noexcept {
    return (static_cast<std::size_t>(c / width_) + 1) * stride_ + static_cast<std::size_t>(c % width_) + 1;
  }
  // The neighbour of b in direction d.
  Bit step(Bit b, int d) const noexcept { return b + static_cast<std::size_t>(step_[static_cast<std::size_t>(d)]); }

  bool contains(Cell c) const noexcept {
    const Bit b = bit_of(c);
    return (words_[b >> 4] >> (b & 15)) & 1u;
  }
  void insert(Cell c) { insert_bit(bit_of(c)); }
  void insert_bit(Bit b) {
    if (!((words_[b >> 4] >> (b & 15)) & 1u)) insert_new(b);
  }
  // Marks a bit known not to be set yet. A word is listed for clear() when its first bit is set,
  // so a walk that stays within a row's word lists nothing more.
  void insert_new(Bit b) {
    const std::uint16_t old = words_[b >> 4];
    words_[b >> 4] = static_cast<std::uint16_t>(old | (1u << (b & 15)));
    if (old == 0) dirty_.push_back(static_cast<std::uint32_t>(b >> 4));
  }
  void clear() noexcept {
    if (unlisted_) {
      std::memset(words_, 0, count_ * sizeof(std::uint16_t));
      unlisted_ = false;
    } else {
      for (std::uint32_t i : dirty_) words_[i] = 0;
    }
    dirty_.clear();
  }
  // Every bit set, the margin's too (a set that starts full and has cells taken out: a fence).
  void fill() noexcept {
    std::memset(words_, 0xff, count_ * sizeof(std::uint16_t));
    dirty_.clear();
    unlisted_ = true;
  }
  void erase(Cell c) noexcept {
    const Bit b = bit_of(c);
    words_[b >> 4] = static_cast<std::uint16_t>(words_[b >> 4] & ~(1u << (b & 15)));
  }
  // This set made equal to `o`, a set of the same grid: one copy of the words, whatever either
  // held. The words set are then not listed, and the next clear() zeroes them all.
  void copy_from(const VisitedSet& o) noexcept {
    std::memcpy(words_, o.words_, count_ * sizeof(std::uint16_t));
    dirty_.clear();
    unlisted_ = true;
  }

  // The directions d whose neighbour of b is in the set.
  unsigned around(Bit b) const noexcept {
    const Bit corner = b - stride_ - 1;  // the south-west neighbour
    const std::uint16_t* w = words_ + (corner >> 4);
    const std::size_t row = stride_ >> 4;
    const unsigned shift = corner & 15, mask = 7u << shift;
    const unsigned below = load2(w) & mask, level = load2(w + row) & mask, above = load2(w + 2 * row) & mask;
    return acoga::detail::neighbourhood_directions[(below | level << 3 | above << 6) >> shift];
  }
  // The same for the union of this set and `also`, a set of the same grid (so the same layout):
  // the words of both are read at the same place and one table lookup serves the two.
  unsigned around(Bit b, const VisitedSet& also) const noexcept {
    const Bit corner = b - stride_ - 1;
    const std::size_t at = corner >> 4, row = stride_ >> 4;
    const std::uint16_t* w = words_ + at;
    const std::uint16_t* v = also.words_ + at;
    const unsigned shift = corner & 15, mask = 7u << shift;
    const unsigned below = (load2(w) | load2(v)) & mask, level = (load2(w + row) | load2(v + row)) & mask,
                   above = (load2(w + 2 * row) | load2(v + 2 * row)) & mask;
    return acoga::detail::neighbourhood_directions[(below | level << 3 | above << 6) >> shift];
  }

 private:
  // Words w[0] and w[1] as one 32-bit number, w[0] the low half.
  static std::uint32_t load2(const std::uint16_t* w) noexcept {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    std::uint32_t two;  // one unaligned load
    std::memcpy(&two, w, 4);
    return two;
#else
    return w[0] | std::uint32_t(w[1]) << 16;
#endif
  }

  static std::size_t stride_of(Cell width) { return (static_cast<std::size_t>(width) + 2 + 15) / 16 * 16; }

  Cell width_ = 1;
  std::size_t stride_ = 16;  // bits per row, margins included, a multiple of 16
  std::size_t count_ = 0;    // words
  std::array<std::ptrdiff_t, 8> step_{};
  acoga::detail::ZeroedBuffer<std::uint16_t> own_;  // empty when the words are kept elsewhere
  std::uint16_t* words_ = nullptr;
  std::vector<std::uint32_t> dirty_;  // the words that hold set bits
  bool unlisted_ = false;             // set bits not in dirty_ (after fill or copy_from)
};

}  // namespace acoga::ops
