// Tighten: what the `taut` parameters apply to a path, string pulling (ops/taut.hpp) and then,
// with a window, exact windows (ops/polish.hpp). One operator, so that the colonies and the GA
// tighten a path the same way.
#pragma once

#include "acoga/ops/polish.hpp"
#include "acoga/ops/taut.hpp"
#include "acoga/params.hpp"

namespace acoga::ops {

struct Tighten {
  Taut taut{};
  Polish polish{};

  explicit Tighten(const Params& p) { polish.window = p.taut_window; }

  // True when the path changed (it is then strictly shorter).
  bool operator()(const Problem& problem, Path& path, Rng& rng) const {
    const bool pulled = taut(problem, path);
    const bool polished = polish.window >= 2 && polish(problem, path, rng);
    return pulled || polished;
  }
};

}  // namespace acoga::ops
