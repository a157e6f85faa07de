// A length on the grid held exactly, as a + b sqrt 2 with integers a and b: every move, every
// octile distance and every sum of them has that form. An incremental search compares sums
// built in different orders (D* Lite's keys), where doubles would break ties by rounding.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <limits>

#include "acoga/diagonal_rule.hpp"
#include "acoga/direction.hpp"
#include "acoga/grid.hpp"
#include "acoga/path.hpp"

namespace acoga::detail {

struct ExactLength {
  std::int64_t a = 0, b = 0;  // a + b sqrt 2; a at its largest: infinity (16 bytes a cell)

  static ExactLength infinity() noexcept { return {std::numeric_limits<std::int64_t>::max(), 0}; }
  bool infinite() const noexcept { return a == std::numeric_limits<std::int64_t>::max(); }
  static ExactLength of_move(int direction) noexcept { return is_diagonal(direction) ? ExactLength{0, 1} : ExactLength{1, 0}; }
  static ExactLength octile(const Grid& grid, Cell p, Cell q, DiagonalRule rule) noexcept {
    const std::int64_t dx = std::abs(grid.x_of(p) - grid.x_of(q)), dy = std::abs(grid.y_of(p) - grid.y_of(q));
    if (rule == DiagonalRule::never) return {dx + dy, 0};
    return {dx > dy ? dx - dy : dy - dx, dx < dy ? dx : dy};
  }

  double value() const noexcept { return infinite() ? std::numeric_limits<double>::infinity() : double(a) + sqrt2 * double(b); }

  friend ExactLength operator+(const ExactLength& x, const ExactLength& y) noexcept {
    if (x.infinite() || y.infinite()) return infinity();
    return {x.a + y.a, x.b + y.b};
  }
  friend bool operator==(const ExactLength& x, const ExactLength& y) noexcept {
    return x.a == y.a && x.b == y.b;
  }
  friend bool operator!=(const ExactLength& x, const ExactLength& y) noexcept { return !(x == y); }
  // x.a + x.b r < y.a + y.b r, r = sqrt 2: (x.a - y.a) < (y.b - x.b) r, decided on squares.
  friend bool operator<(const ExactLength& x, const ExactLength& y) noexcept {
    if (x.infinite() || y.infinite()) return !x.infinite() && y.infinite();
    const __int128 p = x.a - y.a, q = y.b - x.b;
    if (p < 0) return q >= 0 || p * p > 2 * q * q;
    return q > 0 && p * p < 2 * q * q;
  }
  friend bool operator>(const ExactLength& x, const ExactLength& y) noexcept { return y < x; }
  friend bool operator<=(const ExactLength& x, const ExactLength& y) noexcept { return !(y < x); }
};

inline ExactLength min(const ExactLength& x, const ExactLength& y) noexcept { return y < x ? y : x; }

}  // namespace acoga::detail
