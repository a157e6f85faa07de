// The ants of one colony and their solution construction (thesis 3.2.2, Steps 1 to 6): all ants
// start at the start cell and move in synchronous steps; an ant that reaches the goal stops;
// after every step a callback sees the moves just made (the local pheromone update). An ant
// with no legal candidate is in a dead end, where the policy drops it or steps it back.
//
// On a large map a backtracking ant is a depth-first search, and its walk can run to a good
// share of the map's cells. So a walking ant keeps its way as one byte a step (the directions
// it took), and its path in cells is written out only when asked for (Colony::ant): that is
// four times less memory for the walks, and on the thesis's maps only the best ant's path of an
// iteration is ever written out.
#pragma once

#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "acoga/params.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/ops/pheromone.hpp"
#include "acoga/ops/transition.hpp"
#include "acoga/ops/visited.hpp"
#include "acoga/rng.hpp"

namespace acoga::ops {

struct Ant {
  Path path;  // from the start to where the ant stands: valid when had from Colony::ant()
  Cell here = 0;
  VisitedSet::Bit at = 0;  // `here` as a position in `tabu`
  int diagonal = 0;        // diagonal moves on the path (the others are orthogonal)
  bool arrived = false;
  bool active = false;
  bool path_written = false;
  double length = 0;  // orthogonal + diagonal * sqrt 2, exact for equal move counts
  // The direction of each step of the path: way[0, steps). Grown by hand (doubling), since the
  // compiler will not inline vector<uint8_t>::push_back into the inner loop.
  std::vector<std::uint8_t> way;
  std::size_t steps = 0;
  VisitedSet tabu;
};

// What one round of construction produced.
struct Construction {
  std::vector<int> arrived;  // indices of the ants that reached the goal, in ant order
  int best = -1;             // the shortest of them (the first on ties)
  double best_length = std::numeric_limits<double>::infinity();
  double mean_length = std::numeric_limits<double>::quiet_NaN();
  long long steps = 0;       // ant steps taken: moves, backtracks and drops
  long long walks = 0;       // walks started (every ant but where start is the goal)
  long long cut = 0;         // of them, those still walking when limit_walks's bound stopped them
};

// One move made, direction d from cell c, kept as 8 c + d: its index in the pheromone field.
struct Move {
  std::uint32_t index;
  Cell cell() const noexcept { return static_cast<Cell>(index >> 3); }
  int direction() const noexcept { return static_cast<int>(index & 7); }
};

// The moves of one synchronous step, in ant order, as after_step sees them.
struct StepMoves {
  const Move* first;
  std::size_t count;
  const Move* begin() const noexcept { return first; }
  const Move* end() const noexcept { return first + count; }
  std::size_t size() const noexcept { return count; }
  bool empty() const noexcept { return count == 0; }
};

class Colony {
 public:
  // An ant still walking after `max_steps` steps (0: no limit) is dropped.
  Colony(const Problem& problem, int ants, long long max_steps = 0)
      : problem_(&problem),
        max_steps_(max_steps > 0 ? max_steps : -1),
        prefetch_(problem.grid().size() >= prefetch_cells) {
    ants_.resize(static_cast<std::size_t>(ants));
    // One zero-filled block for every ant's tabu set and the closed set: on a large map the
    // pages no ant reaches are never touched.
    const Cell n = problem.grid().size();
    const int w = problem.grid().width();
    const std::size_t words = VisitedSet::words_needed(n, w);
    sets_ = acoga::detail::ZeroedBuffer<std::uint16_t>(words * (ants_.size() + 1));
    for (std::size_t k = 0; k < ants_.size(); ++k) ants_[k].tabu = VisitedSet(n, w, sets_.data() + k * words);
    closed_ = VisitedSet(n, w, sets_.data() + ants_.size() * words);
    step_moves_.resize(static_cast<std::size_t>(ants));
    active_.reserve(static_cast<std::size_t>(ants));
  }

  // The ants' sets live in the colony's storage.
  Colony(const Colony&) = delete;
  Colony& operator=(const Colony&) = delete;

  int size() const noexcept { return static_cast<int>(ants_.size()); }
  // From the next construction on, ants still walking after `steps` synchronous steps are dropped
  // too (the smaller of this and the constructor's limit; 0: only the constructor's).
  void limit_walks(long long steps) noexcept { walk_limit_ = steps > 0 ? steps : -1; }
  // From the next construction on, no ant enters a cell of `fence` (a set of this problem's
  // grid that outlives the colony; nullptr: none): it is read with the closed set, which each
  // construction starts from it instead of from empty.
  void fence(const VisitedSet* fence) noexcept { fence_ = fence; }
  // The ant with its path written out (once an iteration).
  const Ant& ant(int k) {
    Ant& a = ants_[static_cast<std::size_t>(k)];
    if (!a.path_written) {
      write_out(a, a.path);
      a.path_written = true;
    }
    return a;
  }
  double length(int k) const { return ants_[static_cast<std::size_t>(k)].length; }
  // f(cell, direction) for each move of ant k's path, read from its step record: what the Ant
  // System's deposit needs, with no path written out.
  template <class F>
  void for_each_move(int k, F&& f) const {
    const Ant& a = ants_[static_cast<std::size_t>(k)];
    const Cell* const offset = problem_->moves().offsets();
    Cell c = problem_->start();
    for (std::size_t i = 0; i < a.steps; ++i) {
      const int d = a.way[i];
      f(c, d);
      c += offset[d];
    }
  }

  // `after_step(const StepMoves&)` runs after every synchronous step. Ants take their
  // turns in ant order within a step, so a seed fixes every draw.
  template <class Field, class AfterStep>
  Construction construct(const TransitionRule& rule, Field& tau, Heuristic& eta_beta,
                         DeadEnd dead_end, Rng& rng, AfterStep&& after_step) {
    const MoveTable& moves = problem_->moves();
    const Cell start = problem_->start(), goal = problem_->goal();
    active_.clear();
    for (Ant& a : ants_) {
      a.tabu.clear();
      a.steps = 0;
      // A path written out is let go: over the iterations most ants would otherwise come to
      // hold the longest path they ever had, which on a large map is megabytes a colony.
      if (a.path_written) Path().swap(a.path);
      a.path_written = false;
      a.here = start;
      a.at = a.tabu.bit_of(start);
      a.tabu.insert_new(a.at);
      a.length = 0;
      a.diagonal = 0;
      a.arrived = start == goal;
      a.active = !a.arrived;
      if (a.active) active_.push_back(&a);
    }
    // The engine is copied in and out so that its state can stay in registers.
    Rng local = rng;
    walks_ = static_cast<long long>(active_.size());
    cut_ = 0;
    eta_beta.cover(start);
    tau.cover(start);
    const bool share = dead_end == DeadEnd::share || fence_;
    if (fence_) closed_.copy_from(*fence_);
    else if (share) closed_.clear();
    const long long steps = rule.bind(tau, moves, eta_beta, [&](const auto& choose) {
      // Four loops, so that a small map's (heuristic and pheromone complete from the start)
      // carries no code for covering at all.
      const auto go = [&](auto shared, auto lazy) {
        return walk<decltype(shared)::value, decltype(lazy)::value>(choose, moves, goal, dead_end, tau, eta_beta, local,
                                                                    after_step);
      };
      const bool lazy = !(eta_beta.covers_all() && tau.covers_all());
      using T = std::true_type;
      using F = std::false_type;
      if (share) return lazy ? go(T{}, T{}) : go(T{}, F{});
      return lazy ? go(F{}, T{}) : go(F{}, F{});
    });
    rng = local;
    return summarize(steps);
  }

  // Applies `improve(Path&)` to every arrived ant's path and summarizes again. Each path is
  // written out into one scratch path in turn and an improved one is kept as the ant's step
  // record again: on a 512 x 512 map forty written-out paths would be tens of megabytes.
  template <class Improve>
  Construction refine(const Construction& c, Improve&& improve) {
    const MoveTable& moves = problem_->moves();
    for (int k : c.arrived) {
      Ant& a = ants_[static_cast<std::size_t>(k)];
      write_out(a, scratch_);
      if (!improve(scratch_)) continue;
      a.length = path_length(problem_->grid(), scratch_);
      a.steps = scratch_.size() - 1;
      // A shorter path can have more moves (orthogonal ones for diagonal ones).
      if (a.way.size() < a.steps) a.way.resize(a.steps);
      for (std::size_t i = 0; i < a.steps; ++i)
        a.way[i] = static_cast<std::uint8_t>(moves.direction_between(scratch_[i], scratch_[i + 1]));
      a.path_written = false;
    }
    return summarize(c.steps);
  }

 private:
  // The synchronous steps until every ant has arrived or stopped; returns the ant steps taken.
  // Only the ants still walking are visited: on large maps a few long walks outlast the rest
  // by far, and the finished ones must cost nothing. What the loop reads is copied into locals
  // (`choose` too), which the loop's stores cannot alias.
  // Shared: the cells the ants step back from are closed to every ant of the colony until the
  // iteration ends (DeadEnd::share), so that one ant's exhausted pocket is not searched again by
  // the others. A closed cell is one from which the goal cannot be reached but through the
  // closing ant's own way or cells closed before it; yet it may have been another ant's only
  // link to that way, and that ant then searches what is left to it and is dropped. On the
  // 512 x 512 maps closing took the walks from 62 to 185 times c* down to 4 to 48 times
  // (bench/README.md, "Large maps"); tests/cpp/test_colony.cpp measures both effects. With a
  // fence the closed set is read whatever the policy (it starts from the fence), and written only
  // under DeadEnd::share.
  // Lazy: the heuristic and pheromone are made ready (cover()) where the ants move.
  // Never inlined (it runs once a construction, so that costs nothing): the benchmarks count
  // the instructions of an ant step as this function's (bench/README.md, "Instructions per ant
  // step").
  template <bool Shared, bool Lazy, class Rule, class Field, class AfterStep>
  [[gnu::noinline]] long long walk(const Rule rule, const MoveTable& moves, const Cell goal, const DeadEnd dead_end, Field& tau,
                 Heuristic& eta_beta, Rng& engine, AfterStep& after_step) {
    PairedUniform rng(engine);
    const std::uint8_t* const legal = moves.masks();
    long long n = 0;
    // All ants step together, so the limit is on the synchronous steps: nothing per ant step.
    for (long long t = 0; !active_.empty(); ++t) {
      if (t == max_steps_ || t == walk_limit_) {
        if (t == walk_limit_) cut_ = static_cast<long long>(active_.size());
        for (Ant* a : active_) a->active = false;
        break;
      }
      n += static_cast<long long>(active_.size());
      Move* const first = step_moves_.data();  // one slot an ant, so no capacity checks
      Move* out = first;
      Ant** const walking = active_.data();
      Ant** const end = walking + active_.size();
      Ant** still = walking;
      for (Ant** it = walking; it != end; ++it) {
        Ant* const a = *it;
        const Cell here = a->here;
        const unsigned closed = Shared ? a->tabu.around(a->at, closed_) : a->tabu.around(a->at);
        const int d = rule(here, legal[here] & ~closed, rng);
        if (d < 0) {
          if (dead_end != DeadEnd::drop && a->steps > 0) {
            if (Shared && dead_end == DeadEnd::share) closed_.insert_bit(a->at);
            const int back = a->way[--a->steps];  // the dead end stays tabu, so it is not entered again
            a->here = here - static_cast<Cell>(rule.offset[static_cast<std::size_t>(back)]);
            a->diagonal -= back & 1;
            a->at = a->tabu.step(a->at, opposite(back));
            *still++ = a;
          } else {
            a->active = false;
          }
          continue;
        }
        const Cell next = here + static_cast<Cell>(rule.offset[static_cast<std::size_t>(d)]);
        // This ant steps from `next` again only after every other walking ant: time enough for
        // what that step reads to arrive from memory, which on large maps is most of its cost
        // (on small ones everything is in cache already, and the requests would only cost).
        if (prefetch_) {
          rule.prefetch(next);
          __builtin_prefetch(legal + next);
        }
        if (a->steps == a->way.size()) a->way.resize(2 * a->way.size() + 64);
        a->way[a->steps++] = static_cast<std::uint8_t>(d);
        a->here = next;
        a->at = a->tabu.step(a->at, d);
        a->tabu.insert_new(a->at);
        a->diagonal += d & 1;
        *out++ = {static_cast<std::uint32_t>(here) * 8 + static_cast<std::uint32_t>(d)};
        if (next == goal) {
          a->length = double(a->steps - static_cast<std::size_t>(a->diagonal)) + a->diagonal * sqrt2;
          a->arrived = true;
          a->active = false;
        } else {
          *still++ = a;
        }
      }
      active_.resize(static_cast<std::size_t>(still - walking));
      const StepMoves made{first, static_cast<std::size_t>(out - first)};
      // What the ants' next steps read, made ready: the heuristic and pheromone where they now
      // stand. Here, once a synchronous step, rather than in the loop above, where a call that may
      // write memory would make the compiler reload what it holds in registers at every step.
      if (Lazy)
        for (const Move& m : made) {
          const Cell to = m.cell() + static_cast<Cell>(rule.offset[static_cast<std::size_t>(m.direction())]);
          eta_beta.cover(to);
          tau.cover(to);
        }
      if (!made.empty()) after_step(made);
    }
    return n;
  }

  void write_out(const Ant& a, Path& path) const {
    path.resize(a.steps + 1);
    path[0] = problem_->start();
    const Cell* const offset = problem_->moves().offsets();
    for (std::size_t i = 0; i < a.steps; ++i) path[i + 1] = path[i] + offset[a.way[i]];
  }

  Construction summarize(long long steps) const {
    Construction c;
    c.steps = steps;
    c.walks = walks_;
    c.cut = cut_;
    c.arrived.reserve(ants_.size());
    double total = 0;
    for (int k = 0; k < size(); ++k) {
      const Ant& a = ants_[static_cast<std::size_t>(k)];
      if (!a.arrived) continue;
      c.arrived.push_back(k);
      total += a.length;
      if (a.length < c.best_length) c.best_length = a.length, c.best = k;
    }
    if (!c.arrived.empty()) c.mean_length = total / double(c.arrived.size());
    return c;
  }

  const Problem* problem_;
  long long max_steps_;  // -1: no limit
  long long walk_limit_ = -1;
  long long walks_ = 0, cut_ = 0;  // the last construction's, for summarize
  bool prefetch_;
  // From this size (128 x 128) what a step reads (pheromone 32 bytes a cell, heuristic 8, legal
  // moves 1) passes half a megabyte and no longer stays in a core's L2 cache (1 MB here).
  static constexpr Cell prefetch_cells = 16384;
  std::vector<Ant> ants_;
  std::vector<Move> step_moves_;
  Path scratch_;  // refine's written-out path
  std::vector<Ant*> active_;  // the ants still walking, in ant order
  acoga::detail::ZeroedBuffer<std::uint16_t> sets_;  // the ants' tabu sets and the closed set
  VisitedSet closed_;  // DeadEnd::share: the cells closed to every ant this iteration; and the fence
  const VisitedSet* fence_ = nullptr;
};

}  // namespace acoga::ops
