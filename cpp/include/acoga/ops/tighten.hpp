// Tighten: what the `taut` parameters apply to a path, string pulling (ops/taut.hpp) and then,
// with a window, exact windows (ops/polish.hpp). One operator, so that the colonies and the GA
// tighten a path the same way.
#pragma once

#include "acoga/ops/polish.hpp"
#include "acoga/ops/taut.hpp"
#include "acoga/params.hpp"

namespace acoga::ops {

// The parameters tightening reads.
struct TightenConfig {
  int window = 16;  // taut_window; below 2: string pulling only

  static TightenConfig of(const Params& p) noexcept { return {p.taut_window}; }
};

class Tighten {
 public:
  explicit Tighten(TightenConfig config = {}) { polish_.window = config.window; }

  // True when the path changed (it is then strictly shorter).
  bool operator()(const Problem& problem, Path& path, Rng& rng) {
    // A path this left unchanged is a fixed point (nothing changed, nothing drawn): the best
    // path an iteration or a generation brings back again and again is tightened once.
    if (path == fixed_) return false;
    const bool pulled = taut_(problem, path);
    const bool polished = polish_.window >= 2 && polish_(problem, path, rng);
    if (!pulled && !polished) fixed_ = path;
    return pulled || polished;
  }

 private:
  Taut taut_{};
  Polish polish_{};
  // The last fixed point; a Tighten belongs to one run, so it is never shared between threads.
  Path fixed_;
};

}  // namespace acoga::ops
