// What a run needs in memory, known before it starts, so that a run too large for the machine
// is refused with a message naming the map and the parameters, instead of ending in
// std::bad_alloc half-way or in the kernel's OOM killer. acoga-bench and the Python bindings
// both check it.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <string>

#include "acoga/detail/text.hpp"
#include "acoga/error.hpp"
#include "acoga/grid.hpp"
#include "acoga/params.hpp"
#include "acoga/registry.hpp"
#include "acoga/result.hpp"

namespace acoga {

// Bytes one run needs at most, roughly: per cell the pheromone field (8 floats), the heuristic's
// weights (a double) and the shortcut's places (4 bytes); per ant (or GA individual) and cell
// its tabu bits and a share of its walk, and one set more (the closed cells). On a large map a
// run touches only what its ants reach, so this is an upper bound (bench/memory_by_map_size.py
// measured 59 bytes a cell for 40 ants under the defaults before issue 13, when this said 55).
//
// With a corridor, the abstraction (kept with the grid) and the abstract colony's pheromone, at
// most 24 bytes an edge: a cluster of c cells a side has at most 2c/3 entrance pairs on each of
// its four borders (runs of two free pairs between single blocked ones), so at most (8c/3)^2
// edges, about 7 a cell whatever c. Real maps have far fewer (bench/README.md, "Corridor",
// measured no change in peak memory on the 1,024^2 maps).
inline double run_bytes(const Grid& grid, const Params& p) noexcept {
  const double cells = grid.size();
  const double corridor = p.corridor == Corridor::off ? 0 : cells * (64.0 / 9) * 24;
  return cells * (8 * 4 + 8 + 4) + double(std::max(p.ants, p.population) + 1) * (cells / 8 + 4 * cells / 16) + corridor;
}

inline double physical_memory_bytes() noexcept {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
}

// Refuses `runs_in_flight` runs at once when they would need more than 80 % of the machine's memory.
inline void require_memory(const Grid& grid, const Params& p, long long runs_in_flight) {
  const double need = run_bytes(grid, p) * double(std::max(1LL, runs_in_flight));
  const double have = physical_memory_bytes();
  if (have > 0 && need > 0.8 * have)
    throw InvalidArgument("this would need about " + detail::format_number(need / 1e9) + " GB for " +
                          std::to_string(runs_in_flight) + " run" + (runs_in_flight == 1 ? "" : "s") + " at once on a " +
                          std::to_string(grid.width()) + " x " + std::to_string(grid.height()) + " map with " +
                          std::to_string(std::max(p.ants, p.population)) + " ants (or individuals); the machine has " +
                          detail::format_number(have / 1e9) + " GB (fewer ants, a smaller population or fewer threads may fit)");
}

// The bytes a run's snapshots (result.hpp) would hold, estimated before it starts from the
// planner's phases (registry.hpp): per frame of a colony phase the field (4 bytes a cell) and two
// paths, per frame of a phase of paths its paths and two more, a path taken as width + height
// cells (a staircase across the map; the run's paths are shortened, so most are shorter). A
// phase of n rows has n / every frames and one more at its end.
inline double snapshot_bytes(const Grid& grid, Algorithm a, const Params& p, int every) {
  if (every <= 0) return 0;
  const double path = 4.0 * double(grid.width() + grid.height());
  const auto value = [&](std::string_view name) { return param_spec(name).get(p); };
  const AlgorithmSpec& s = spec(a);
  double bytes = 0;
  for (int i = 0; i < s.phase_count; ++i) {
    const PhaseSpec& phase = s.phases[static_cast<std::size_t>(i)];
    const int rows = static_cast<int>(value(phase.rows));
    const double frames = rows > 0 ? double(rows / every + 1) : 0.0;
    const double paths = phase.paths.empty() ? 1.0 : value(phase.paths);
    bytes += frames * (phase.kind == Phase::aca ? 4.0 * double(grid.size()) + 2 * path : (paths + 2) * path);
  }
  return bytes;
}

// Refuses snapshots whose estimate exceeds their limit, with what would fit.
inline void require_snapshot_memory(const Grid& grid, Algorithm a, const Params& p, const SnapshotOptions& o) {
  if (o.every < 0) throw InvalidArgument("snapshot every " + std::to_string(o.every) + ": must be 0 (none) or a row count of 1 or more");
  if (!(o.max_bytes > 0)) throw InvalidArgument("the snapshots' byte limit must be positive, got " + detail::format_number(o.max_bytes));
  const double need = snapshot_bytes(grid, a, p, o.every);
  if (need > o.max_bytes)
    throw InvalidArgument("snapshots every " + std::to_string(o.every) + " rows would need about " +
                          detail::format_number(need / 1e6) + " MB on a " + std::to_string(grid.width()) + " x " +
                          std::to_string(grid.height()) + " map, over their limit of " +
                          detail::format_number(o.max_bytes / 1e6) + " MB: snapshot less often (a larger every) or raise the limit");
}

}  // namespace acoga
