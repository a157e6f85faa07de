// Moving AI benchmark files (Sturtevant, "Benchmarks for Grid-Based Pathfinding", 2012):
// `.map` grids and `.map.scen` scenario lists. Files list rows top first; the library's y axis
// points up, so file row r is y = height - 1 - r. Errors name the file and line.
#pragma once

#include <algorithm>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "acoga/detail/text.hpp"
#include "acoga/error.hpp"
#include "acoga/grid.hpp"

namespace acoga::io {

// Passable: '.', 'G' (ground), 'S' (swamp). Blocked: '@', 'O' (out of bounds), 'T' (trees),
// 'W' (water), as the GPPC-2012 reference loader reads them. Anything else is an error.
inline int movingai_cell(char ch) noexcept {
  switch (ch) {
    case '.': case 'G': case 'S': return 0;
    case '@': case 'O': case 'T': case 'W': return 1;
    default: return -1;
  }
}

inline Grid parse_map(std::istream& in, const std::string& source) {
  std::string line;
  long line_no = 0;
  long long width = -1, height = -1;
  bool have_type = false, have_map = false;
  auto fail = [&](const std::string& what) -> ParseError { return ParseError(source, line_no, what); };

  while (!have_map && std::getline(in, line)) {
    ++line_no;
    detail::strip_cr(line);
    if (line_no == 1) detail::strip_bom(line);
    const auto fields = detail::split_fields(line);
    if (fields.empty()) throw fail("blank line in the header");
    const std::string_view key = fields[0];
    if (key == "map") {
      if (fields.size() != 1) throw fail("'map' takes no value");
      have_map = true;
      break;
    }
    if (key != "type" && key != "height" && key != "width")
      throw fail("unexpected header line " + detail::quoted(line) +
                 " (expected 'type octile', 'height N', 'width N', then 'map')");
    if (fields.size() != 2) throw fail("header line " + detail::quoted(line) + " needs exactly one value");
    if (key == "type") {
      if (have_type) throw fail("'type' given twice");
      if (fields[1] != "octile") throw fail("map type " + detail::quoted(fields[1]) + " is not supported (expected 'octile')");
      have_type = true;
      continue;
    }
    long long& target = key == "height" ? height : width;
    if (target >= 0) throw fail("'" + std::string(key) + "' given twice");
    const auto v = detail::parse_count(fields[1]);
    if (!v) throw fail(std::string(key) + " " + detail::quoted(fields[1]) + " is not a non-negative whole number");
    target = *v;
  }
  if (line_no == 0) throw ParseError(source, 1, "file is empty (expected the header line 'type octile')");
  if (!have_type) throw fail("missing 'type octile' header line");
  if (height < 0) throw fail("missing 'height' header line");
  if (width < 0) throw fail("missing 'width' header line");
  if (!have_map) throw fail("missing 'map' line after the header");
  try {
    Grid::check_size(width, height);
  } catch (const InvalidArgument& e) {
    throw fail(e.what());
  }

  const auto w = static_cast<std::size_t>(width);
  const auto h = static_cast<std::size_t>(height);
  std::vector<std::uint8_t> top_first;  // grows with the file, not with the header's claim
  for (std::size_t r = 0; r < h; ++r) {
    if (!std::getline(in, line)) {
      ++line_no;
      throw fail("file ends after " + std::to_string(r) + " of " + std::to_string(h) + " map rows");
    }
    ++line_no;
    detail::strip_cr(line);
    if (line.size() != w)
      throw fail("map row " + std::to_string(r + 1) + " has " + std::to_string(line.size()) +
                 " cells, expected width " + std::to_string(w));
    for (std::size_t col = 0; col < w; ++col) {
      const int b = movingai_cell(line[col]);
      if (b < 0)
        throw fail("unknown map character " + detail::quoted(std::string_view(&line[col], 1)) +
                   " in column " + std::to_string(col + 1) + " (expected one of . G S @ O T W)");
      top_first.push_back(static_cast<std::uint8_t>(b));
    }
  }
  while (std::getline(in, line)) {
    ++line_no;
    detail::strip_cr(line);
    if (!detail::trim(line).empty())
      throw fail("text after the last of " + std::to_string(h) + " map rows: " + detail::quoted(line));
  }
  std::vector<std::uint8_t> cells(w * h);
  for (std::size_t r = 0; r < h; ++r)
    std::copy_n(top_first.begin() + static_cast<std::ptrdiff_t>(r * w), w,
                cells.begin() + static_cast<std::ptrdiff_t>((h - 1 - r) * w));
  return Grid(static_cast<int>(width), static_cast<int>(height), std::move(cells));
}

inline Grid parse_map(const std::string& text, const std::string& source = "<string>") {
  std::istringstream in(text);
  return parse_map(in, source);
}

inline Grid read_map(const std::string& path) {
  auto in = detail::open_input(path);
  return parse_map(in, path);
}

inline void write_map(const Grid& grid, std::ostream& out) {
  out << "type octile\nheight " << grid.height() << "\nwidth " << grid.width() << "\nmap\n";
  std::string row(static_cast<std::size_t>(grid.width()), '.');
  for (int y = grid.height() - 1; y >= 0; --y) {
    for (int x = 0; x < grid.width(); ++x) row[static_cast<std::size_t>(x)] = grid.blocked(grid.index(x, y)) ? '@' : '.';
    out << row << '\n';
  }
}

inline std::string format_map(const Grid& grid) {
  std::ostringstream out;
  write_map(grid, out);
  return out.str();
}

// One line of a scenario file. Coordinates are as the file gives them: x the column, y the row
// counted from the top. `line` is the line number in the file.
struct Scenario {
  long long bucket = 0;
  std::string map;
  int map_width = 0, map_height = 0;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  double optimal_length = 0;
  long line = 0;

  // The benchmark writes 0 for a start and goal in disconnected regions (GPPC-2012 rmtst01).
  bool marked_unreachable() const noexcept {
    return optimal_length == 0 && (start_x != goal_x || start_y != goal_y);
  }
  Cell start_cell(const Grid& g) const { return cell(g, start_x, start_y); }
  Cell goal_cell(const Grid& g) const { return cell(g, goal_x, goal_y); }

 private:
  Cell cell(const Grid& g, int x, int y) const {
    if (g.width() != map_width || g.height() != map_height)
      throw InvalidArgument("scenario on line " + std::to_string(line) + " is for a " +
                            std::to_string(map_width) + " x " + std::to_string(map_height) +
                            " map, not " + std::to_string(g.width()) + " x " + std::to_string(g.height()));
    return g.index(x, g.height() - 1 - y);
  }
};

inline std::vector<Scenario> parse_scenarios(std::istream& in, const std::string& source) {
  std::string line;
  long line_no = 0;
  auto fail = [&](const std::string& what) { return ParseError(source, line_no, what); };
  std::vector<Scenario> out;
  bool have_version = false;
  while (std::getline(in, line)) {
    ++line_no;
    detail::strip_cr(line);
    if (line_no == 1) detail::strip_bom(line);
    const auto f = detail::split_fields(line);
    if (f.empty()) continue;
    if (!have_version) {
      if (f[0] != "version" || f.size() != 2 || !detail::parse_real(f[1]))
        throw fail("expected 'version N' as the first line, got " + detail::quoted(line));
      have_version = true;
      continue;
    }
    if (f.size() != 9)
      throw fail("expected 9 fields (bucket, map, width, height, start x, start y, goal x, goal y, "
                 "optimal length), got " + std::to_string(f.size()));
    Scenario s;
    s.line = line_no;
    s.map = std::string(f[1]);
    static const char* names[] = {"bucket", "", "width", "height", "start x", "start y", "goal x", "goal y"};
    long long v[8] = {};
    for (int i : {0, 2, 3, 4, 5, 6, 7}) {
      const auto n = detail::parse_count(f[static_cast<std::size_t>(i)]);
      if (!n) throw fail(std::string(names[i]) + " " + detail::quoted(f[static_cast<std::size_t>(i)]) + " is not a non-negative whole number");
      v[i] = *n;
    }
    try {
      Grid::check_size(v[2], v[3]);
    } catch (const InvalidArgument& e) {
      throw fail(e.what());
    }
    if (v[4] >= v[2] || v[6] >= v[2]) throw fail("x coordinate outside the map width " + std::to_string(v[2]));
    if (v[5] >= v[3] || v[7] >= v[3]) throw fail("y coordinate outside the map height " + std::to_string(v[3]));
    const auto opt = detail::parse_real(f[8]);
    if (!opt || *opt < 0) throw fail("optimal length " + detail::quoted(f[8]) + " is not a non-negative number");
    s.bucket = v[0];
    s.map_width = static_cast<int>(v[2]);
    s.map_height = static_cast<int>(v[3]);
    s.start_x = static_cast<int>(v[4]);
    s.start_y = static_cast<int>(v[5]);
    s.goal_x = static_cast<int>(v[6]);
    s.goal_y = static_cast<int>(v[7]);
    s.optimal_length = *opt;
    out.push_back(std::move(s));
  }
  if (!have_version) {
    ++line_no;
    throw fail("empty scenario file (expected 'version N' as the first line)");
  }
  return out;
}

inline std::vector<Scenario> read_scenarios(const std::string& path) {
  auto in = detail::open_input(path);
  return parse_scenarios(in, path);
}

}  // namespace acoga::io
