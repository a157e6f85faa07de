// D* Lite (Koenig and Likhachev 2002, the optimised version of their Figure 4): the exact
// incremental planner a robot uses on a map it learns as it drives. It searches backwards from
// the goal, so that when the robot moves and cells change only the values the change reaches
// are repaired; its paths are as short as A*'s from scratch on the same map.
//
// A reference beside the registry's planners, not one of them: it draws no random numbers and
// has no parameters. The verbs are the planning session's (session.hpp): plan, update, replan.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include "acoga/detail/cpu_clock.hpp"
#include "acoga/detail/exact_length.hpp"
#include "acoga/grid.hpp"
#include "acoga/map_change.hpp"
#include "acoga/moves.hpp"
#include "acoga/path.hpp"
#include "acoga/result.hpp"

namespace acoga {

class DStarLite {
 public:
  DStarLite(Grid grid, DiagonalRule rule)
      : grid_(std::move(grid)), moves_(grid_, rule), rule_(rule),
        g_(static_cast<std::size_t>(grid_.size()), Length::infinity()), rhs_(g_), stamp_(g_.size(), 0), open_(g_.size(), 0),
        touched_flag_(g_.size(), 0) {}

  const Grid& grid() const noexcept { return grid_; }
  DiagonalRule rule() const noexcept { return rule_; }
  // Vertices expanded (made consistent or raised) since the object was made.
  long long expansions() const noexcept { return expansions_; }
  bool planned() const noexcept { return goal_ >= 0; }
  Cell goal() const noexcept { return goal_; }

  // A search from scratch to a new goal (what was learnt of the old one is dropped).
  RunResult plan(Cell start, Cell goal) {
    const detail::Stopwatch clock;
    grid_.require_free(start, "start");
    grid_.require_free(goal, "goal");
    reset();
    goal_ = goal;
    last_ = start;
    km_ = Length{};
    set_rhs(goal, Length{});
    push(goal);
    return solve(start, clock);
  }

  // Changes cells without planning; the next replan repairs what they reach.
  void update(const std::vector<Cell>& blocked, const std::vector<Cell>& freed) {
    check_change(grid_, blocked, freed);
    std::vector<Cell> around;
    auto apply = [&](Cell c, bool value) {
      if (grid_.blocked(c) == value) return;
      grid_.set_blocked(c, value);
      const int x = grid_.x_of(c), y = grid_.y_of(c);
      moves_.refresh_around(grid_, x, y);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (grid_.contains(x + dx, y + dy)) around.push_back(grid_.index(x + dx, y + dy));
    };
    for (Cell c : blocked) apply(c, true);
    for (Cell c : freed) apply(c, false);
    if (!planned()) return;
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    // Only the cells beside a change have edges whose cost changed; their rhs is recomputed
    // from their successors, the rest stay as they were.
    for (Cell u : around) {
      if (u != goal_) set_rhs(u, best_successor(u));
      update_vertex(u);
    }
  }

  // From a new start to the same goal on the map as it now is.
  RunResult replan(Cell start) {
    const detail::Stopwatch clock;
    if (!planned()) throw InvalidArgument("replan before plan: give the goal with plan(start, goal) first");
    grid_.require_free(start, "start");
    km_ = km_ + Length::octile(grid_, last_, start, rule_);
    last_ = start;
    return solve(start, clock);
  }

 private:
  using Length = detail::ExactLength;
  // Keys compare exactly (detail::ExactLength): ties on paper are ties here, whatever order
  // the sums were built in, so no vertex on the path is left with a stale g.
  struct Key {
    Length k1 = Length::infinity(), k2 = Length::infinity();
    bool operator<(const Key& o) const noexcept { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
  };
  struct Entry {
    Key key;
    Cell cell;
    std::uint32_t stamp;  // the entry is current while it equals the cell's stamp_ and the cell is open
    // std::priority_queue pops the largest: the smallest key first, then the smaller cell.
    bool operator<(const Entry& o) const noexcept {
      if (key < o.key) return false;
      if (o.key < key) return true;
      return cell > o.cell;
    }
  };

  std::size_t at(Cell c) const noexcept { return static_cast<std::size_t>(c); }
  Length h(Cell c) const noexcept { return Length::octile(grid_, last_, c, rule_); }
  Key key_of(Cell c) const noexcept {
    const Length m = detail::min(g_[at(c)], rhs_[at(c)]);
    return {m + h(c) + km_, m};
  }
  void touch(Cell c) {
    if (!touched_flag_[at(c)]) touched_flag_[at(c)] = 1, touched_.push_back(c);
  }
  void set_g(Cell c, Length v) { touch(c), g_[at(c)] = v; }
  void set_rhs(Cell c, Length v) { touch(c), rhs_[at(c)] = v; }
  void push(Cell c) {
    touch(c);
    open_[at(c)] = 1;
    queue_.push({key_of(c), c, ++stamp_[at(c)]});
  }
  void update_vertex(Cell u) {
    if (g_[at(u)] != rhs_[at(u)]) push(u);
    else open_[at(u)] = 0;  // its entries in the queue go stale
  }
  // min over the moves u -> s of c(u, s) + g(s): rhs(u) for u other than the goal.
  Length best_successor(Cell u) const noexcept {
    Length best = Length::infinity();
    for (unsigned m = moves_.mask(u); m; m &= m - 1) {
      const int d = lowest_direction(m);
      best = detail::min(best, Length::of_move(d) + g_[at(moves_.neighbor(u, d))]);
    }
    return best;
  }
  // The first entry still current, stale ones dropped; no key (infinite) when none is.
  Key top_key() {
    while (!queue_.empty()) {
      const Entry& e = queue_.top();
      if (open_[at(e.cell)] && stamp_[at(e.cell)] == e.stamp) return e.key;
      queue_.pop();
    }
    return {};
  }

  void compute(Cell start) {
    for (Key top = top_key(); !queue_.empty() && (top < key_of(start) || g_[at(start)] < rhs_[at(start)]);
         top = top_key()) {
      const Cell u = queue_.top().cell;
      queue_.pop();
      open_[at(u)] = 0;
      if (top < key_of(u)) {  // its key rose with km: back in at the new one
        push(u);
        continue;
      }
      ++expansions_;
      // The graph is undirected (every rule's moves are symmetric): u's predecessors are its
      // successors.
      if (rhs_[at(u)] < g_[at(u)]) {
        set_g(u, rhs_[at(u)]);
        for (unsigned m = moves_.mask(u); m; m &= m - 1) {
          const int d = lowest_direction(m);
          const Cell s = moves_.neighbor(u, d);
          const Length through = Length::of_move(d) + g_[at(u)];
          if (s != goal_ && through < rhs_[at(s)]) set_rhs(s, through);
          update_vertex(s);
        }
      } else {
        set_g(u, Length::infinity());
        if (u != goal_) set_rhs(u, best_successor(u));
        update_vertex(u);
        for (unsigned m = moves_.mask(u); m; m &= m - 1) {
          const Cell s = moves_.neighbor(u, lowest_direction(m));
          if (s != goal_) set_rhs(s, best_successor(s));
          update_vertex(s);
        }
      }
    }
  }

  RunResult solve(Cell start, const detail::Stopwatch& clock) {
    RunResult r;
    r.rule = rule_;
    if (grid_.blocked(goal_)) {
      r.status = Status::unreachable;
    } else {
      compute(start);
      if (rhs_[at(start)].infinite()) {
        r.status = Status::unreachable;
      } else {
        r.path = follow(start);
        r.length = path_length(grid_, r.path);
        r.status = Status::solved;
      }
    }
    r.optimal_length = r.length;  // exact: its own c* (inf when unreachable)
    r.seconds = clock.seconds();
    r.cpu_seconds = clock.cpu_seconds();
    return r;
  }

  // Down the g values from the start: each step to the successor s minimising c(u, s) + g(s).
  Path follow(Cell start) const {
    Path path{start};
    for (Cell u = start; u != goal_;) {
      Length best = Length::infinity();
      Cell next = -1;
      for (unsigned m = moves_.mask(u); m; m &= m - 1) {
        const int d = lowest_direction(m);
        const Cell s = moves_.neighbor(u, d);
        const Length v = Length::of_move(d) + g_[at(s)];
        if (v < best) best = v, next = s;
      }
      if (next < 0 || path.size() > static_cast<std::size_t>(grid_.size()))
        throw std::logic_error("acoga internal error: D* Lite's g values lead nowhere from cell " +
                               std::to_string(Grid::serial_of(u)));
      path.push_back(u = next);
    }
    return path;
  }

  // Back to no search: only the cells a search touched are cleared, so that a plan on a large
  // map costs what it reaches.
  void reset() {
    for (Cell c : touched_) {
      g_[at(c)] = rhs_[at(c)] = Length::infinity();
      open_[at(c)] = 0;
      touched_flag_[at(c)] = 0;
    }
    touched_.clear();
    queue_ = {};
  }

  Grid grid_;
  MoveTable moves_;
  DiagonalRule rule_;
  std::vector<Length> g_, rhs_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> open_, touched_flag_;
  std::vector<Cell> touched_;
  std::priority_queue<Entry> queue_;
  Cell goal_ = -1, last_ = -1;
  Length km_;
  long long expansions_ = 0;
};

}  // namespace acoga
