// What every query on a grid derives from it alike (the legal-move table, the connectivity
// labels and the cluster abstraction of each diagonal rule), built once and shared: the first query that asks builds it,
// under a lock, so that plan_many's threads build it once and the per-query setup does not grow
// with the map. A change of the grid drops it; a copy of the grid derives its own.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <mutex>
#include <utility>

namespace acoga::detail {

class DerivedCache {
 public:
  // One slot per kind of derived data, diagonal rule and key (what else the data depends on,
  // below `keys`: the abstraction's cluster size; 0 for the others).
  enum Kind : std::size_t { moves = 0, components = 1, abstraction = 2, kinds = 3 };
  static constexpr std::size_t rules = 4;
  static constexpr std::size_t keys = 17;

  DerivedCache() = default;
  DerivedCache(const DerivedCache&) noexcept {}
  DerivedCache& operator=(const DerivedCache&) noexcept {
    clear();
    return *this;
  }

  // The slot's value, made by make() (a std::shared_ptr<const T>) if the slot is empty.
  template <class T, class Make>
  std::shared_ptr<const T> get(Kind kind, std::size_t rule, Make&& make) const {
    return get<T>(kind, rule, 0, std::forward<Make>(make));
  }
  template <class T, class Make>
  std::shared_ptr<const T> get(Kind kind, std::size_t rule, std::size_t key, Make&& make) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<const void>& slot = slots_[(kind * rules + rule) * keys + key];
    if (!slot) slot = std::forward<Make>(make)();
    return std::static_pointer_cast<const T>(slot);
  }

  // The slot's value if it has one (null if not), made by nothing.
  template <class T>
  std::shared_ptr<const T> find(Kind kind, std::size_t rule, std::size_t key = 0) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return std::static_pointer_cast<const T>(slots_[(kind * rules + rule) * keys + key]);
  }

  // Fills the slot with a value made elsewhere: data the caller brought up to date after a
  // change of the grid, which dropped it (a session's move table, patched around the cells it
  // changed, session.hpp). The value must be what get's make() would build now.
  template <class T>
  void put(Kind kind, std::size_t rule, std::shared_ptr<const T> value, std::size_t key = 0) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    slots_[(kind * rules + rule) * keys + key] = std::move(value);
  }

  void clear() noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto& s : slots_) s.reset();
  }

 private:
  // A cache: filling it does not change what the grid is, so const queries may fill it.
  mutable std::mutex mutex_;
  mutable std::array<std::shared_ptr<const void>, kinds * rules * keys> slots_{};
};

}  // namespace acoga::detail
