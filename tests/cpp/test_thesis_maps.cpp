// The thesis's maps (rebuilt in maps/, see maps/README.md): the optimal lengths it prints, under
// its corner-cutting rule, and the obstacle counts it states.
#include <gtest/gtest.h>

#include "acoga/astar.hpp"
#include "acoga/io/movingai.hpp"
#include "test_support.hpp"

using namespace acoga;

namespace {
struct ThesisCase {
  const char* map;
  int start, goal;
  double optimum;
};
}  // namespace

TEST(ThesisMaps, OptimaUnderTheRuleAlwaysMatchTheThesis) {
  const ThesisCase cases[] = {
      {"map01.map", 1, 100, 4 + 7 * sqrt2}, {"map02.map", 1, 100, 6 + 6 * sqrt2},
      {"map03.map", 1, 100, 4 + 7 * sqrt2}, {"map04.map", 1, 100, 6 + 6 * sqrt2},
      {"map05.map", 6, 96, 5 + 4 * sqrt2},  {"map05.map", 41, 70, 5 + 4 * sqrt2},
  };
  for (const auto& c : cases) {
    const Grid g = io::read_map(test::repo_path(std::string("maps/") + c.map));
    EXPECT_EQ(g.width(), 10);
    EXPECT_EQ(g.height(), 10);
    const auto sp = shortest_path(g, g.cell_of_serial(c.start), g.cell_of_serial(c.goal), DiagonalRule::always);
    EXPECT_NEAR(sp.length, c.optimum, 1e-9) << c.map << " " << c.start << " -> " << c.goal;
  }
}

TEST(ThesisMaps, StatedObstacleCounts) {
  EXPECT_EQ(io::read_map(test::repo_path("maps/map03.map")).obstacle_count(), 20);
  EXPECT_EQ(io::read_map(test::repo_path("maps/map04.map")).obstacle_count(), 40);
}
