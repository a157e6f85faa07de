// Hostile Moving AI input: each malformed file gets one clear ParseError naming file and line,
// never a crash, an allocation the size of a header's claim, or a silently wrong grid.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "acoga/detail/text.hpp"
#include "acoga/io/movingai.hpp"
#include "test_support.hpp"

using namespace acoga;
using namespace std::string_literals;

namespace {

std::string map_error(const std::string& text) { return test::map_error(text, "h.map"); }
std::string scen_error(const std::string& text) { return test::scen_error(text, "h.scen"); }

const std::string scen_head = "version 1\n0\tm.map\t2\t2\t0\t0\t1\t1\t";

}  // namespace

TEST(ParseReal, IsStrictAndLocaleFree) {
  EXPECT_EQ(detail::parse_real("1.41421356"), 1.41421356);
  EXPECT_EQ(detail::parse_real("0"), 0.0);
  EXPECT_EQ(detail::parse_real("-2.5"), -2.5);
  EXPECT_EQ(detail::parse_real("1e3"), 1000.0);
  for (const char* bad : {"", "\v1", " 1", "1 ", "0x1p0", "inf", "nan", "1e999", "1,5", "+1", "1.5x", "."})
    EXPECT_FALSE(detail::parse_real(bad)) << detail::quoted(bad);
}

TEST(ParseCount, RejectsSignsAndOverlongNumbers) {
  EXPECT_EQ(detail::parse_count("0"), 0);
  EXPECT_EQ(detail::parse_count("999999999999999999"), 999999999999999999LL);
  for (const char* bad : {"", "-1", "+1", "1.0", "1e3", "0x10", "9999999999999999999", " 1"})
    EXPECT_FALSE(detail::parse_count(bad)) << bad;
}

TEST(MovingAIHostile, ByteOrderMarkAndCrlfAreAccepted) {
  const Grid g = io::parse_map("\xEF\xBB\xBFtype octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n");
  EXPECT_EQ(g.width(), 2);
  EXPECT_EQ(g.obstacle_count(), 1);
  std::istringstream in("\xEF\xBB\xBFversion 1\r\n0\tm.map\t2\t2\t0\t0\t1\t1\t1.41421356\r\n");
  EXPECT_EQ(io::parse_scenarios(in, "s.scen").size(), 1u);
  // A mark anywhere else is text like any other.
  EXPECT_NE(map_error("type octile\n\xEF\xBB\xBFheight 1\n").find("h.map:2: unexpected header line"), std::string::npos);
}

TEST(MovingAIHostile, BinaryBytesAreShownEscaped) {
  EXPECT_EQ(map_error("type octile\nheight 1\nwidth 2\nmap\n.\x01\n"),
            "h.map:5: unknown map character '\\x01' in column 2 (expected one of . G S @ O T W)");
  EXPECT_EQ(map_error("type octile\nheight 1\nwidth 2\nmap\n.\0\n"s),
            "h.map:5: unknown map character '\\x00' in column 2 (expected one of . G S @ O T W)");
  EXPECT_EQ(map_error("\x7f\x45LF\x02\x01"), "h.map:1: unexpected header line '\\x7fELF\\x02\\x01' (expected "
                                             "'type octile', 'height N', 'width N', then 'map')");
}

TEST(MovingAIHostile, HeaderProblems) {
  EXPECT_EQ(map_error("map\n"), "h.map:1: missing 'type octile' header line");
  EXPECT_EQ(map_error("type octile\nheight 2 3\n"), "h.map:2: header line 'height 2 3' needs exactly one value");
  EXPECT_EQ(map_error("type octile\nwidth\n"), "h.map:2: header line 'width' needs exactly one value");
  EXPECT_EQ(map_error("type octile\nheight 1.5\n"), "h.map:2: height '1.5' is not a non-negative whole number");
  EXPECT_EQ(map_error("type octile\n\nheight 1\n"), "h.map:2: blank line in the header");
  EXPECT_EQ(map_error("type octile\ntype octile\n"), "h.map:2: 'type' given twice");
  EXPECT_EQ(map_error("type octile\nheight 1\nwidth 1\nmap extra\n"), "h.map:4: 'map' takes no value");
}

TEST(MovingAIHostile, SizeLimitIsCheckedBeforeTheRows) {
  // 2 x 2^26 cells: one over the limit, refused at the 'map' line without reading a row.
  const std::string msg = map_error("type octile\nheight 67108864\nwidth 2\nmap\n..\n");
  EXPECT_EQ(msg.rfind("h.map:4: grid of 2 x 67108864 cells is larger than the limit of 67108864 cells", 0), 0u) << msg;
}

TEST(MovingAIHostile, ScenarioNumbers) {
  EXPECT_EQ(scen_error(scen_head + "1e999\n"), "h.scen:2: optimal length '1e999' is not a non-negative number");
  EXPECT_EQ(scen_error(scen_head + "0x1p0\n"), "h.scen:2: optimal length '0x1p0' is not a non-negative number");
  EXPECT_EQ(scen_error(scen_head + "\v1\n"), "h.scen:2: optimal length '\\x0b1' is not a non-negative number");
  EXPECT_EQ(scen_error(scen_head + "-1\n"), "h.scen:2: optimal length '-1' is not a non-negative number");
  EXPECT_EQ(scen_error("version 1\n0\tm.map\ttwo\t2\t0\t0\t1\t1\t1\n"),
            "h.scen:2: width 'two' is not a non-negative whole number");
  EXPECT_EQ(scen_error("version 1\n0\tm.map\t99999999999\t2\t0\t0\t1\t1\t1\n")
                .rfind("h.scen:2: grid of 99999999999 x 2 cells is larger than the limit", 0),
            0u);
  EXPECT_EQ(scen_error("version 1\n0\tm.map\t2\t2\t0\t0\t1\t2\t1\n"), "h.scen:2: y coordinate outside the map height 2");
  EXPECT_EQ(scen_error("version\n"), "h.scen:1: expected 'version N' as the first line, got 'version'");
  EXPECT_EQ(scen_error("\n\n"), "h.scen:3: empty scenario file (expected 'version N' as the first line)");
}
