#include <gtest/gtest.h>

#include <sstream>

#include "acoga/io/movingai.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {

std::string map_error(const std::string& text) { return test::map_error(text, "bad.map"); }
std::string scen_error(const std::string& text) { return test::scen_error(text, "bad.scen"); }

const std::string header = "type octile\nheight 2\nwidth 3\nmap\n";

}  // namespace

TEST(MovingAIMap, ReadsRowsTopFirstIntoBottomFirstCells) {
  const Grid g = io::parse_map(header + "@..\n.T.\n");
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_TRUE(g.blocked(g.index(0, 1)));  // '@' top-left
  EXPECT_TRUE(g.blocked(g.index(1, 0)));  // 'T' bottom middle
  EXPECT_EQ(g.obstacle_count(), 2);
}

TEST(MovingAIMap, CharactersAndCrlf) {
  const Grid g = io::parse_map("type octile\r\nheight 1\r\nwidth 7\r\nmap\r\n.GS@OTW\r\n");
  for (int x = 0; x < 3; ++x) EXPECT_TRUE(g.free(x));
  for (int x = 3; x < 7; ++x) EXPECT_TRUE(g.blocked(x));
}

TEST(MovingAIMap, WriteThenReadRoundTrips) {
  const Grid g = io::parse_map(header + "@..\n.@.\n");
  EXPECT_EQ(io::format_map(g), header + "@..\n.@.\n");
  EXPECT_EQ(io::parse_map(io::format_map(g)), g);
}

TEST(MovingAIMap, MalformedFilesNameFileAndLine) {
  EXPECT_EQ(map_error(""), "bad.map:1: file is empty (expected the header line 'type octile')");
  EXPECT_EQ(map_error("height 2\nwidth 3\nmap\n"), "bad.map:3: missing 'type octile' header line");
  EXPECT_EQ(map_error("type octile\nheight 2\nwidth 3\n"), "bad.map:3: missing 'map' line after the header");
  EXPECT_EQ(map_error("type hex\n"), "bad.map:1: map type 'hex' is not supported (expected 'octile')");
  EXPECT_EQ(map_error("type octile\nheigth 2\n"),
            "bad.map:2: unexpected header line 'heigth 2' (expected 'type octile', 'height N', 'width N', then 'map')");
  EXPECT_EQ(map_error("type octile\nheight -2\n"), "bad.map:2: height '-2' is not a non-negative whole number");
  EXPECT_EQ(map_error("type octile\nheight two\n"), "bad.map:2: height 'two' is not a non-negative whole number");
  EXPECT_EQ(map_error("type octile\nheight 2\nheight 2\n"), "bad.map:3: 'height' given twice");
  EXPECT_EQ(map_error("type octile\nwidth 3\nmap\n"), "bad.map:3: missing 'height' header line");
  EXPECT_EQ(map_error(header + "...\n..\n"), "bad.map:6: map row 2 has 2 cells, expected width 3");
  EXPECT_EQ(map_error(header + "....\n...\n"), "bad.map:5: map row 1 has 4 cells, expected width 3");
  EXPECT_EQ(map_error(header + "...\n"), "bad.map:6: file ends after 1 of 2 map rows");
  EXPECT_EQ(map_error(header + "...\n.x.\n"),
            "bad.map:6: unknown map character 'x' in column 2 (expected one of . G S @ O T W)");
  EXPECT_EQ(map_error(header + "...\n...\n...\n"), "bad.map:7: text after the last of 2 map rows: '...'");
  EXPECT_EQ(map_error("type octile\nheight 0\nwidth 3\nmap\n"), "bad.map:4: grid size must be positive, got 3 x 0");
}

TEST(MovingAIMap, HugeDimensionsAreRefusedBeforeAllocating) {
  const std::string msg = map_error("type octile\nheight 999999999\nwidth 999999999\nmap\n");
  EXPECT_NE(msg.find("bad.map:4: grid of 999999999 x 999999999 cells is larger than the limit"), std::string::npos) << msg;
  EXPECT_NE(map_error("type octile\nheight 99999999999999999999\n").find("not a non-negative whole number"), std::string::npos);
}

TEST(MovingAIMap, MissingFile) {
  EXPECT_THROW(io::read_map(test::repo_path("no/such/file.map")), FileNotFound);
}

TEST(MovingAIScen, ReadsFieldsAndConvertsCoordinates) {
  std::istringstream in("version 1\n0\tx.map\t3\t2\t0\t0\t2\t1\t2.41421356\n\n");
  const auto s = io::parse_scenarios(in, "x.scen");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].line, 2);
  EXPECT_EQ(s[0].map, "x.map");
  EXPECT_DOUBLE_EQ(s[0].optimal_length, 2.41421356);
  const Grid g(3, 2);
  EXPECT_EQ(s[0].start_cell(g), g.index(0, 1));  // file row 0 = the top row
  EXPECT_EQ(s[0].goal_cell(g), g.index(2, 0));
  EXPECT_THROW(s[0].start_cell(Grid(4, 2)), InvalidArgument);
}

TEST(MovingAIScen, MalformedLinesNameFileAndLine) {
  EXPECT_EQ(scen_error(""), "bad.scen:1: empty scenario file (expected 'version N' as the first line)");
  EXPECT_EQ(scen_error("0\tx.map\t3\t2\t0\t0\t2\t1\t2\n"),
            "bad.scen:1: expected 'version N' as the first line, got '0\\x09x.map\\x093\\x092\\x090\\x090\\x092\\x091\\x092'");
  EXPECT_NE(scen_error("version 1\n0\tx.map\t3\t2\t0\t0\t2\n").find("bad.scen:2: expected 9 fields"), std::string::npos);
  EXPECT_EQ(scen_error("version 1\n0\tx.map\t3\t2\t-1\t0\t2\t1\t2\n"),
            "bad.scen:2: start x '-1' is not a non-negative whole number");
  EXPECT_EQ(scen_error("version 1\n0\tx.map\t3\t2\t3\t0\t2\t1\t2\n"), "bad.scen:2: x coordinate outside the map width 3");
  EXPECT_EQ(scen_error("version 1\n0\tx.map\t3\t2\t0\t0\t2\t1\tnan\n"),
            "bad.scen:2: optimal length 'nan' is not a non-negative number");
}
