// The robot's workspace as W x H cells, free or blocked (thesis 3.1).
//
// Inside C++ a cell is a 0-based index y * W + x, with y = 0 the bottom row. The thesis's serial
// numbers (1..W*H from the bottom-left, left to right, then bottom to top) are index + 1; they
// appear only at the boundary (Python, command lines, files). Cell (x, y) has centre
// (x + 0.5, y + 0.5).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "acoga/detail/derived_cache.hpp"
#include "acoga/error.hpp"

namespace acoga {

using Cell = std::int32_t;

// Largest map accepted (8192 x 8192). Checked before anything is allocated, so that a file
// announcing a huge map is refused rather than exhausting memory.
inline constexpr std::int64_t max_grid_cells = std::int64_t{1} << 26;

class Grid {
 public:
  Grid() = default;

  Grid(int width, int height) : Grid(width, height, std::vector<std::uint8_t>()) {}

  // `blocked` holds one byte per cell in index order (bottom row first); empty means all free.
  Grid(int width, int height, std::vector<std::uint8_t> blocked)
      : width_(width), height_(height), blocked_(std::move(blocked)) {
    check_size(width, height);
    const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (blocked_.empty()) blocked_.assign(n, 0);
    if (blocked_.size() != n)
      throw InvalidArgument("grid of " + std::to_string(width) + " x " + std::to_string(height) +
                            " needs " + std::to_string(n) + " cells, got " +
                            std::to_string(blocked_.size()));
    for (auto& b : blocked_) b = b ? 1 : 0;
  }

  static void check_size(std::int64_t width, std::int64_t height) {
    if (width <= 0 || height <= 0)
      throw InvalidArgument("grid size must be positive, got " + std::to_string(width) + " x " +
                            std::to_string(height));
    if (width > max_grid_cells || height > max_grid_cells || width * height > max_grid_cells)
      throw InvalidArgument("grid of " + std::to_string(width) + " x " + std::to_string(height) +
                            " cells is larger than the limit of " +
                            std::to_string(max_grid_cells) + " cells");
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  Cell size() const noexcept { return static_cast<Cell>(blocked_.size()); }

  bool contains(Cell c) const noexcept { return c >= 0 && c < size(); }
  bool contains(int x, int y) const noexcept {
    return x >= 0 && y >= 0 && x < width_ && y < height_;
  }

  Cell index(int x, int y) const noexcept { return y * width_ + x; }
  int x_of(Cell c) const noexcept { return c % width_; }
  int y_of(Cell c) const noexcept { return c / width_; }

  bool blocked(Cell c) const noexcept { return blocked_[static_cast<std::size_t>(c)] != 0; }
  bool free(Cell c) const noexcept { return !blocked(c); }
  // Off the map counts as blocked, which is what every move check wants.
  bool blocked_at(int x, int y) const noexcept { return !contains(x, y) || blocked(index(x, y)); }

  void set_blocked(Cell c, bool value) {
    blocked_.at(static_cast<std::size_t>(c)) = value ? 1 : 0;
    derived_.clear();
  }

  Cell obstacle_count() const noexcept {
    Cell count = 0;
    for (auto b : blocked_) count += b;
    return count;
  }

  const std::vector<std::uint8_t>& cells() const noexcept { return blocked_; }
  const std::uint8_t* data() const noexcept { return blocked_.data(); }

  // Serial numbers (1-based) to index with a range check, for input from outside.
  Cell cell_of_serial(long long serial, const char* what = "cell") const {
    if (serial < 1 || serial > size())
      throw InvalidArgument(std::string(what) + " " + std::to_string(serial) +
                            " is off the map (serials run from 1 to " + std::to_string(size()) +
                            ")");
    return static_cast<Cell>(serial - 1);
  }
  static long long serial_of(Cell c) noexcept { return static_cast<long long>(c) + 1; }

  // The cell must be on the map and free: what start and goal cells need.
  void require_free(Cell c, const char* what) const {
    if (!contains(c))
      throw InvalidArgument(std::string(what) + " " + std::to_string(serial_of(c)) +
                            " is off the map (serials run from 1 to " + std::to_string(size()) +
                            ")");
    if (blocked(c))
      throw InvalidArgument(std::string(what) + " " + std::to_string(serial_of(c)) + " (x=" +
                            std::to_string(x_of(c)) + ", y=" + std::to_string(y_of(c)) +
                            ") is an obstacle");
  }

  bool operator==(const Grid& o) const {
    return width_ == o.width_ && height_ == o.height_ && blocked_ == o.blocked_;
  }

  // What queries derive from the grid once (moves.hpp, connectivity.hpp); not part of its value.
  const detail::DerivedCache& derived() const noexcept { return derived_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> blocked_;
  detail::DerivedCache derived_;
};

}  // namespace acoga
