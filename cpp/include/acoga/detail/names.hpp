// Looking an enumerator up by its name, with an error that lists the names there are.
#pragma once

#include <string>
#include <string_view>

#include "acoga/error.hpp"

namespace acoga::detail {

// `all` lists every enumerator; to_string(e) must be found by argument-dependent lookup.
template <class Enum, class All>
Enum parse_name(std::string_view name, const All& all, const char* what) {
  for (Enum e : all)
    if (to_string(e) == name) return e;
  std::string known;
  for (Enum e : all) {
    if (!known.empty()) known += ", ";
    known += to_string(e);
  }
  throw InvalidArgument("unknown " + std::string(what) + " '" + std::string(name) + "' (expected one of: " + known + ")");
}

}  // namespace acoga::detail
