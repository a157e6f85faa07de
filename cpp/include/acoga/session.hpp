// A planning session: one planner of the registry on its own copy of a map that changes, asked
// again and again for the same goal from where the robot now is. plan(start, goal) is a plan as
// plan_with gives it; update(blocked, freed) changes cells without planning; replan(start) plans
// from a new start to the same goal on the map as it now is, warm as `reuse` says:
//
//   none  a cold plan;
//   path  the last plan's path carried over (cut behind the robot, its cells blocked now dropped,
//         the gaps rejoined by the GA's insertion walks, ops/repair.hpp) is handed to the planner
//         in place of the corridor's paths (Problem::warm_paths): a colony's path to beat, one
//         individual of the GA's first population, SA's first solution; the corridor's phase
//         does not run, and no band fences the colony in.
//   keep  also what the planner learnt (planner_memory.hpp) as it was: a colony's field where it
//         moved from tau0 (Problem::warm_field), the GA's final population and SA's current
//         solution, each carried over as the path is and handed over beside it.
//   local keep, less what lies near the cells changed since the last plan (within
//         reset_radius cells): the field there back to tau0, the paths through there dropped;
//         the pheromone-reset strategies of dynamic ACO (Guntsch and Middendorf 2001).
//
// Plan k of a session (the plan 0, replan k k) draws from stream_seed(seed, k) (rng.hpp), the
// carrying-over from stream 1 of that seed: a session is a function of its seed and its calls,
// and with reuse = none replan k is plan_with on the same map with seed stream_seed(seed, k),
// record for record. A replan's seconds, cpu_seconds and ant_steps include the carrying-over.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acoga/detail/cpu_clock.hpp"
#include "acoga/detail/names.hpp"
#include "acoga/map_change.hpp"
#include "acoga/moves.hpp"
#include "acoga/ops/repair.hpp"
#include "acoga/planner.hpp"

namespace acoga {

enum class Reuse : std::uint8_t { none, path, keep, local };

inline constexpr std::array<Reuse, 4> all_reuses = {Reuse::none, Reuse::path, Reuse::keep, Reuse::local};

// reuse = local's radius unless told: a colony's fresh field around a change, about the size of
// the detour a new obstacle asks for on a street or in a room.
inline constexpr double default_reset_radius = 8;

inline constexpr std::string_view to_string(Reuse r) noexcept {
  switch (r) {
    case Reuse::none: return "none";
    case Reuse::path: return "path";
    case Reuse::keep: return "keep";
    case Reuse::local: return "local";
  }
  return "?";
}

inline Reuse parse_reuse(std::string_view name) { return detail::parse_name<Reuse>(name, all_reuses, "reuse"); }

class Session {
 public:
  Session(Grid grid, Algorithm algorithm, DiagonalRule rule, Params params, std::uint64_t seed, Reuse reuse,
          bool reference = true, double reset_radius = default_reset_radius)
      : grid_(std::move(grid)), algorithm_(algorithm), rule_(rule), params_(std::move(params)), seed_(seed),
        reuse_(reuse), reference_(reference), reset_radius_(reset_radius) {
    validate(params_);
    if (!(reset_radius >= 0 && reset_radius <= 1e6))
      throw InvalidArgument("reset_radius must be 0 to 1e6 cells, got " + std::to_string(reset_radius));
  }

  const Grid& grid() const noexcept { return grid_; }
  Algorithm algorithm() const noexcept { return algorithm_; }
  DiagonalRule rule() const noexcept { return rule_; }
  const Params& params() const noexcept { return params_; }
  Reuse reuse() const noexcept { return reuse_; }
  std::uint64_t seed() const noexcept { return seed_; }
  bool planned() const noexcept { return goal_ >= 0; }
  Cell goal() const noexcept { return goal_; }
  int replans() const noexcept { return k_; }  // since the last plan
  double reset_radius() const noexcept { return reset_radius_; }

  // A new query: what was learnt of the last one is dropped; stream 0.
  PlanOutput plan(Cell start, Cell goal) {
    grid_.require_free(start, "start");
    grid_.require_free(goal, "goal");
    goal_ = goal;
    k_ = 0;
    last_.clear();
    memory_ = {};
    changed_.clear();
    return keep(run(start));
  }

  // The move table the next plan needs is patched around the changed cells, not rebuilt: on a
  // 256 x 256 map a rebuild is a millisecond or two, about what a warm replan's search costs.
  void update(const std::vector<Cell>& blocked, const std::vector<Cell>& freed) {
    check_change(grid_, blocked, freed);
    const auto moves = grid_.derived().find<MoveTable>(detail::DerivedCache::moves, static_cast<std::size_t>(rule_));
    const std::size_t before = changed_.size();
    for (Cell c : blocked) {
      if (grid_.free(c)) changed_.push_back(c);
      grid_.set_blocked(c, true);
    }
    for (Cell c : freed) {
      if (grid_.blocked(c)) changed_.push_back(c);
      grid_.set_blocked(c, false);
    }
    if (moves)
      patch_move_table(grid_, rule_, *moves, std::vector<Cell>(changed_.begin() + static_cast<std::ptrdiff_t>(before),
                                                             changed_.end()));
  }

  PlanOutput replan(Cell start) {
    if (!planned()) throw InvalidArgument("replan before plan: give the goal with plan(start, goal) first");
    grid_.require_free(start, "start");
    ++k_;
    return keep(run(start));
  }

 private:
  // Plan k_ from `start`, handed what `reuse` carries over of the plans before (nothing on plan 0).
  PlanOutput run(Cell start) {
    const detail::Stopwatch clock;
    const std::uint64_t seed = stream_seed(seed_, static_cast<std::uint64_t>(k_));
    if (grid_.blocked(goal_)) return blocked_goal(seed, clock);
    Problem problem(grid_, start, goal_, rule_);
    const bool memory = reuse_ == Reuse::keep || reuse_ == Reuse::local;
    std::vector<Path> warm;
    SparseField field;
    long long steps = 0;
    if (k_ > 0 && reuse_ != Reuse::none) {
      const std::vector<std::uint8_t> near = reuse_ == Reuse::local ? near_changes() : std::vector<std::uint8_t>{};
      const auto reset = [&](Cell c) { return !near.empty() && near[static_cast<std::size_t>(c)]; };
      Rng rng(stream_seed(seed, 1));
      std::vector<const Path*> from{&last_};
      if (memory)
        for (const Path& p : memory_.paths)
          if (std::none_of(p.begin(), p.end(), reset)) from.push_back(&p);
      for (const Path* p : from) {
        if (p->empty()) continue;
        auto path = carried(problem, *p, rng, steps);
        if (path && std::find(warm.begin(), warm.end(), *path) == warm.end()) warm.push_back(std::move(*path));
      }
      if (memory)
        for (std::size_t i = 0; i < memory_.field.cells.size(); ++i)
          if (!reset(memory_.field.cells[i]))
            field.cells.push_back(memory_.field.cells[i]), field.values.push_back(memory_.field.values[i]);
    }
    problem.set_warm_paths(warm.empty() ? nullptr : &warm);
    problem.set_warm_field(field.empty() ? nullptr : &field);
    PlanOptions options;
    options.reference = reference_;
    options.keep_memory = memory;
    PlanOutput out = detail::run_timed(clock, problem, algorithm_, params_, seed, options, nullptr);
    out.result.ant_steps += steps;
    memory_ = std::move(out.result.memory);
    out.result.memory = {};
    changed_.clear();
    return out;
  }

  // Per cell: within reset_radius of a cell changed since the last plan.
  std::vector<std::uint8_t> near_changes() const {
    std::vector<std::uint8_t> near(static_cast<std::size_t>(grid_.size()), 0);
    const int r = static_cast<int>(reset_radius_);
    for (Cell c : changed_) {
      const int x = grid_.x_of(c), y = grid_.y_of(c);
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
          if (grid_.contains(x + dx, y + dy) && dx * dx + dy * dy <= reset_radius_ * reset_radius_)
            near[static_cast<std::size_t>(grid_.index(x + dx, y + dy))] = 1;
    }
    return near;
  }

  // The last path as a path of the new query: from the robot's cell on (or from it to the
  // path's nearest cell), its blocked cells dropped and each gap bridged by an insertion walk.
  // None when a walk fails.
  static std::optional<Path> carried(const Problem& problem, const Path& last, Rng& rng, long long& steps) {
    const Grid& grid = problem.grid();
    const Cell start = problem.start();
    auto at = std::find(last.begin(), last.end(), start);
    Path cells;
    if (at == last.end()) {
      at = std::min_element(last.begin(), last.end(), [&](Cell a, Cell b) {
        return octile_distance(grid, start, a, problem.rule()) < octile_distance(grid, start, b, problem.rule());
      });
      cells.push_back(start);
    }
    cells.insert(cells.end(), at, last.end());
    if (cells.back() != problem.goal()) return std::nullopt;
    std::optional<Path> path = ops::reconnect(problem, cells, ops::Insertion{}, rng, &steps);
    if (!path || !check_path(grid, problem.moves(), start, problem.goal(), *path)) return std::nullopt;
    return path;
  }

  // An update blocked the goal: unreachable, with nothing run (plan refuses such a goal).
  PlanOutput blocked_goal(std::uint64_t seed, const detail::Stopwatch& clock) const {
    PlanOutput out;
    RunResult& r = out.result;
    r.status = Status::unreachable;
    r.seed = seed;
    r.rule = rule_;
    r.params = params_;
    r.optimal_length = reference_ ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
    r.seconds = clock.seconds();
    r.cpu_seconds = clock.cpu_seconds();
    return out;
  }

  PlanOutput keep(PlanOutput out) {
    if (!out.result.path.empty()) last_ = out.result.path;
    return out;
  }

  Grid grid_;
  Algorithm algorithm_;
  DiagonalRule rule_;
  Params params_;
  std::uint64_t seed_;
  Reuse reuse_;
  bool reference_;
  double reset_radius_;
  PlannerMemory memory_;     // what the last plan's planner learnt (keep, local)
  std::vector<Cell> changed_;  // cells an update changed since the last plan
  Cell goal_ = -1;
  int k_ = 0;
  Path last_;  // the best path of the last plan that found one
};

}  // namespace acoga
