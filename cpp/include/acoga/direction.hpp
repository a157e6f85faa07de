// The eight move directions, counter-clockwise from east. Odd directions are diagonals, so the
// opposite of d is (d + 4) % 8 and the cost of d depends on its parity only.
#pragma once

#include <array>
#include <cstdint>

namespace acoga {

inline constexpr int direction_count = 8;
inline constexpr double sqrt2 = 1.41421356237309504880;

//                                               E  NE  N  NW   W  SW   S  SE
inline constexpr std::array<int, 8> direction_dx = {1, 1, 0, -1, -1, -1, 0, 1};
inline constexpr std::array<int, 8> direction_dy = {0, 1, 1, 1, 0, -1, -1, -1};
inline constexpr std::array<double, 8> direction_cost = {1, sqrt2, 1, sqrt2, 1, sqrt2, 1, sqrt2};

// Direction sets are bytes, bit d for direction d. GCC and Clang builtins (the library needs one
// of them already for the random engine's 128-bit multiply): one instruction each.
inline int lowest_direction(unsigned set) noexcept { return __builtin_ctz(set); }  // set != 0
inline int direction_count_in(unsigned set) noexcept { return __builtin_popcount(set); }

inline constexpr bool is_diagonal(int d) noexcept { return (d & 1) != 0; }
inline constexpr int opposite(int d) noexcept { return (d + 4) & 7; }

// The direction of a unit step (dx, dy), or -1 when (dx, dy) is not one of the eight.
inline constexpr int direction_of(int dx, int dy) noexcept {
  for (int d = 0; d < direction_count; ++d)
    if (direction_dx[d] == dx && direction_dy[d] == dy) return d;
  return -1;
}

}  // namespace acoga
