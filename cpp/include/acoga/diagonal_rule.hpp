// When may a diagonal move pass the corner of an obstacle? The names are those of the
// python-pathfinding package, so that results compare with it by name.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "acoga/detail/names.hpp"

namespace acoga {

enum class DiagonalRule : std::uint8_t {
  always,                   // only the two end cells are checked (textbook MATLAB codes, the thesis)
  if_at_most_one_obstacle,  // at most one of the two cells beside the diagonal is blocked
  only_when_no_obstacle,    // both cells beside the diagonal are free (Moving AI benchmarks)
  never,                    // 4-connected
};

inline constexpr DiagonalRule default_diagonal_rule = DiagonalRule::only_when_no_obstacle;

inline constexpr std::array<DiagonalRule, 4> all_diagonal_rules = {
    DiagonalRule::always, DiagonalRule::if_at_most_one_obstacle,
    DiagonalRule::only_when_no_obstacle, DiagonalRule::never};

inline constexpr std::string_view to_string(DiagonalRule rule) noexcept {
  switch (rule) {
    case DiagonalRule::always: return "always";
    case DiagonalRule::if_at_most_one_obstacle: return "if_at_most_one_obstacle";
    case DiagonalRule::only_when_no_obstacle: return "only_when_no_obstacle";
    case DiagonalRule::never: return "never";
  }
  return "?";
}

inline DiagonalRule parse_diagonal_rule(std::string_view name) {
  return detail::parse_name<DiagonalRule>(name, all_diagonal_rules, "diagonal rule");
}

// Whether a diagonal step is allowed, given how many of the two orthogonal cells beside it
// are blocked (0, 1 or 2). End cells are checked separately.
inline constexpr bool diagonal_allowed(DiagonalRule rule, int blocked_beside) noexcept {
  switch (rule) {
    case DiagonalRule::always: return true;
    case DiagonalRule::if_at_most_one_obstacle: return blocked_beside <= 1;
    case DiagonalRule::only_when_no_obstacle: return blocked_beside == 0;
    case DiagonalRule::never: return false;
  }
  return false;
}

}  // namespace acoga
