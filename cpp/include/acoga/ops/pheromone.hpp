// The pheromone field: one value per directed move (cell x 8 directions) and its updates.
//
// Values are stored divided by a global scale factor, so that evaporating every move (Ant
// System, MMAS) is one multiplication instead of a pass over the whole field; the bounds
// [tau_min, tau_max] are applied on every read and write. An iteration therefore costs what the
// ants touch, not the size of the map.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "acoga/detail/zeroed_buffer.hpp"
#include "acoga/moves.hpp"
#include "acoga/params.hpp"
#include "acoga/path.hpp"
#include "acoga/planner_memory.hpp"
#include "acoga/problem.hpp"

namespace acoga::ops {

struct PheromoneLevels {
  double tau0, tau_min, tau_max;
};

// The parameters the levels are resolved from (0: automatic).
struct LevelsConfig {
  double tau0 = 0, tau_min = 0, tau_max = 0, Q = 1, rho = 0.5;

  static LevelsConfig of(const Params& p) noexcept { return {p.tau0, p.tau_min, p.tau_max, p.Q, p.rho}; }
};

// Resolves the automatic (0) levels against the octile distance from start to goal, a lower
// bound of every path's length: tau0 = 0.1 / bound, tau_max = Q / (rho * bound), the MMAS
// bound with the lower bound standing in for the best length, and tau_min = tau_max / 1000.
inline PheromoneLevels resolve_levels(const Problem& problem, const LevelsConfig& p) {
  const double bound = std::max(1.0, octile_distance(problem.grid(), problem.start(), problem.goal(), problem.rule()));
  PheromoneLevels l{};
  l.tau0 = p.tau0 > 0 ? p.tau0 : 0.1 / bound;
  l.tau_max = p.tau_max > 0 ? p.tau_max : p.Q / (std::max(p.rho, 1e-3) * bound);
  l.tau_min = p.tau_min > 0 ? p.tau_min : l.tau_max / 1000;
  if (l.tau_min > l.tau_max)
    throw InvalidArgument("tau_min (" + detail::format_number(l.tau_min) + ") is above tau_max (" +
                          detail::format_number(l.tau_max) + ") once the automatic levels are resolved");
  l.tau0 = std::clamp(l.tau0, l.tau_min, l.tau_max);
  return l;
}

// A field's effective values, cells x 8 directions: what a run hands out at its end.
using PheromoneArray = Eigen::Array<double, Eigen::Dynamic, 8, Eigen::RowMajor>;

// `Value` is the storage type; values are computed in double either way.
template <class Value>
class BasicPheromoneField {
 public:
  using Array = PheromoneArray;

  BasicPheromoneField(Cell cells, PheromoneLevels levels)
      : levels_(levels),
        raw_(static_cast<std::size_t>(cells) * 8),
        ready_((static_cast<std::size_t>(cells) >> block_shift) + 1, 0),
        cells_(cells),
        // Stored values reach tau_max / scale: fold before that leaves Value's range.
        fold_below_(std::max(levels.tau_max / (double(std::numeric_limits<Value>::max()) / 16), 1e-280)) {
    if (raw_.size() * sizeof(Value) <= eager_bytes) cover_all();  // small: filling is cheaper than checking
  }

  const PheromoneLevels& levels() const noexcept { return levels_; }
  Cell cells() const noexcept { return cells_; }

  // Makes c's values readable through the readers: a colony calls it for every cell an ant
  // stands on (the readers themselves do not check, so that a step costs no more than before).
  void cover(Cell c) {
    if (!ready_[static_cast<std::size_t>(c) >> block_shift]) fill_block(static_cast<std::size_t>(c) >> block_shift);
  }
  bool covers_all() const noexcept { return filled_ == ready_.size(); }

  // Writes clamp to [tau_min, tau_max] and the scale only ever shrinks, so a stored value never
  // reads above tau_max (to Value's precision): only the lower bound needs applying on a read.
  double get(Cell c, int d) const noexcept {
    const Value v = ready_[static_cast<std::size_t>(c) >> block_shift] ? raw_[index(c, d)] : untouched();
    return std::max(double(v) * scale_, levels_.tau_min);
  }
  void set(Cell c, int d, double value) {
    cover(c);
    raw_[index(c, d)] = static_cast<Value>(clamp(value) * inverse_scale_);
  }

  // get() as plain data, for the transition rule's inner loop: row(c)[d] is get(c, d) for a
  // covered cell. Valid until the next evaporate_all() (which changes the scale); other writes
  // show through it. Raw pointers, not Eigen blocks: the rule copies this small struct and reads
  // 8 values a step.
  struct Reader {
    const Value* raw;
    double scale, tau_min;
    struct Row {
      const Value* values;
      double scale, tau_min;
      double operator[](unsigned d) const noexcept { return std::max(double(values[d]) * scale, tau_min); }
    };
    Row row(Cell c) const noexcept { return {raw + static_cast<std::size_t>(c) * 8, scale, tau_min}; }
    void prefetch(Cell c) const noexcept { __builtin_prefetch(raw + static_cast<std::size_t>(c) * 8); }
  };
  Reader reader() const noexcept { return {raw_.data(), scale_, levels_.tau_min}; }
  // Until the first evaporate_all() (for ever, under ACS) every stored value is its effective
  // value: writes clamp, and the local update stays between two values within the bounds.
  struct ExactReader {
    const Value* raw;
    const Value* row(Cell c) const noexcept { return raw + static_cast<std::size_t>(c) * 8; }
    void prefetch(Cell c) const noexcept { __builtin_prefetch(row(c)); }
  };
  bool exact() const noexcept { return exact_; }
  ExactReader exact_reader() const noexcept { return {raw_.data()}; }

  // Thesis Step 4, eq. 6: tau <- (1 - rho) tau + rho * tau0 on a move just made.
  void local_update(Cell c, int d, double rho) { set(c, d, (1 - rho) * get(c, d) + rho * levels_.tau0); }

  // The same on every move of one synchronous step (`moves` holds .index = 8 cell + direction,
  // moves from cells the ants stood on, so covered). The result lies between the value and
  // tau0, both within the bounds, so it needs no clamping; the constants are read once, as every
  // store would otherwise make the compiler reload them.
  template <class Moves>
  void local_update(const Moves& moves, double rho) noexcept {
    const double keep = 1 - rho, add = rho * levels_.tau0, lo = levels_.tau_min;
    const double scale = scale_, inverse = inverse_scale_;
    Value* raw = raw_.data();
    if (exact_) {
      for (const auto& m : moves) raw[m.index] = static_cast<Value>(keep * raw[m.index] + add);
    } else {
      for (const auto& m : moves)
        raw[m.index] = static_cast<Value>((keep * std::max(raw[m.index] * scale, lo) + add) * inverse);
    }
  }

  // Thesis eq. 7 and 8 on every move of a path: tau <- (1 - rate) tau + rate * Q / L.
  void reinforce(const MoveTable& moves, const Path& path, double length, double rate, double Q) {
    for_each_move(moves, path, [&](Cell c, int d) { set(c, d, (1 - rate) * get(c, d) + rate * Q / length); });
  }

  // Ant System deposit: tau <- tau + amount on a move, or on every move of a path.
  void deposit(Cell c, int d, double amount) { set(c, d, get(c, d) + amount); }
  void deposit(const MoveTable& moves, const Path& path, double amount) {
    for_each_move(moves, path, [&](Cell c, int d) { deposit(c, d, amount); });
  }

  // Every move at once: tau <- (1 - rho) tau, in O(1). The scale is folded back into the values
  // only when the stored values near the top of Value's range: for floats and the automatic
  // levels, once in about 120 iterations at rho = 0.5 (once in 18 at rho = 0.99; for doubles,
  // once in 900), so its O(cells) pass is a small share of an iteration.
  void evaporate_all(double rho) {
    exact_ = false;
    if (rho >= 1) {
      raw_.fill_zero();
      std::fill(ready_.begin(), ready_.end(), std::uint8_t{1});
      filled_ = ready_.size();
      scale_ = inverse_scale_ = 1;
      return;
    }
    scale_ *= 1 - rho;
    if (scale_ < fold_below_) {
      cover_all();
      for (std::size_t i = 0; i < raw_.size(); ++i) raw_[i] = static_cast<Value>(double(raw_[i]) * scale_);
      scale_ = 1;
    }
    inverse_scale_ = 1 / scale_;
  }

  // The effective values (bounds applied), cells x 8, for analysis and plots.
  Array values() const {
    Array a(cells_, 8);
    for (Cell c = 0; c < cells_; ++c)
      for (int d = 0; d < 8; ++d) a(c, d) = std::min(get(c, d), levels_.tau_max);
    return a;
  }

  // The cells whose values moved from tau0, with their effective values: what a planning
  // session keeps of the field (planner_memory.hpp). Only filled blocks are read.
  SparseField touched() const {
    SparseField out;
    const Value first = untouched();
    for (std::size_t b = 0; b < ready_.size(); ++b) {
      if (!ready_[b]) continue;
      const Cell end = static_cast<Cell>(std::min<std::size_t>(static_cast<std::size_t>(cells_), (b + 1) << block_shift));
      for (Cell c = static_cast<Cell>(b << block_shift); c < end; ++c) {
        bool moved = false;
        for (int d = 0; d < 8 && !moved; ++d) moved = exact_ ? raw_[index(c, d)] != first : true;
        if (!moved) continue;
        std::array<double, 8> v;
        for (int d = 0; d < 8; ++d) v[static_cast<std::size_t>(d)] = std::min(get(c, d), levels_.tau_max);
        out.cells.push_back(c);
        out.values.push_back(v);
      }
    }
    return out;
  }
  // Takes a kept field's values (clamped to this field's bounds); the other cells keep tau0.
  void load(const SparseField& kept) {
    for (std::size_t i = 0; i < kept.cells.size(); ++i)
      if (kept.cells[i] < cells_)
        for (int d = 0; d < 8; ++d) set(kept.cells[i], d, kept.values[i][static_cast<std::size_t>(d)]);
  }

  template <class F>
  static void for_each_move(const MoveTable& moves, const Path& path, F&& f) {
    for (std::size_t i = 1; i < path.size(); ++i) {
      const int d = moves.direction_between(path[i - 1], path[i]);
      if (d >= 0) f(path[i - 1], d);
    }
  }

 private:
  double clamp(double v) const noexcept { return std::min(std::max(v, levels_.tau_min), levels_.tau_max); }

  static std::size_t index(Cell c, int d) noexcept { return static_cast<std::size_t>(c) * 8 + static_cast<std::size_t>(d); }
  // What every value of a block not yet filled holds: tau0 as first stored (scale 1). A fold
  // fills every block first, so it stays right after one.
  Value untouched() const noexcept { return static_cast<Value>(levels_.tau0); }
  void fill_block(std::size_t b) {
    const std::size_t first = (b << block_shift) * 8, last = std::min(raw_.size(), ((b + 1) << block_shift) * 8);
    std::fill(raw_.data() + first, raw_.data() + last, untouched());
    ready_[b] = 1;
    ++filled_;
  }
  void cover_all() {
    for (std::size_t b = 0; b < ready_.size(); ++b)
      if (!ready_[b]) fill_block(b);
  }

  // Cells come in blocks of 2^block_shift, filled with tau0 when a run first reaches one: a run
  // pays for the blocks its ants reach, not for the map (8 MB of writes and 2048 page faults on
  // a 512 x 512 map, 25 times A*'s time for a short query). 512 cells are 16 KB of floats.
  static constexpr unsigned block_shift = 9;
  static constexpr std::size_t eager_bytes = 64 * 1024;  // fields this small are filled at once
  PheromoneLevels levels_;
  acoga::detail::ZeroedBuffer<Value> raw_;  // untouched pages cost nothing
  std::vector<std::uint8_t> ready_;          // per block: filled
  std::size_t filled_ = 0;                    // blocks filled
  Cell cells_;
  double fold_below_;
  double scale_ = 1, inverse_scale_ = 1;  // effective value = max(raw * scale, tau_min)
  bool exact_ = true;                     // effective value = raw
};

// The field in doubles. The planners keep theirs in floats: it is a run's largest structure
// (cells x 8 values; 8 MB instead of 16 MB on a 512 x 512 map, per run in flight), and seven
// digits are far finer than any choice of the rule depends on.
using PheromoneField = BasicPheromoneField<double>;
using CompactPheromoneField = BasicPheromoneField<float>;

}  // namespace acoga::ops
