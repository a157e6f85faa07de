// The four planners by name. Each is a type in algorithms/ with one interface,
//
//   void run(const Problem&, const Params&, Rng&, RunResult&, ops::PheromoneArray* final_pheromone) const;
//
// that runs from the seeded Rng, fills the result's path, length, history and counts, and, when
// `final_pheromone` is not null, leaves the final field there (the GA, without one, leaves it).
// planner.hpp maps each enumerator to its type and adds what every run shares (A*, timing, checks).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "acoga/detail/names.hpp"

namespace acoga {

enum class Algorithm : std::uint8_t { ga, aca, ga_aca, aca_ga };

inline constexpr std::array<Algorithm, 4> all_algorithms = {Algorithm::ga, Algorithm::aca, Algorithm::ga_aca,
                                                            Algorithm::aca_ga};

inline constexpr std::string_view to_string(Algorithm a) noexcept {
  switch (a) {
    case Algorithm::ga: return "ga";
    case Algorithm::aca: return "aca";
    case Algorithm::ga_aca: return "ga-aca";
    case Algorithm::aca_ga: return "aca-ga";
  }
  return "?";
}

inline Algorithm parse_algorithm(std::string_view name) {
  return detail::parse_name<Algorithm>(name, all_algorithms, "algorithm");
}

}  // namespace acoga
