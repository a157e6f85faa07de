#include <gtest/gtest.h>

#include "acoga/grid.hpp"
#include "test_support.hpp"

using namespace acoga;

TEST(Grid, ThesisNumberingOnTenByTen) {
  const Grid g(10, 10);
  // Serial s has index s - 1; thesis eq. (1): x = mod(s - 1, 10), y = int((s - 1) / 10).
  for (long long s = 1; s <= 100; ++s) {
    const Cell c = g.cell_of_serial(s);
    EXPECT_EQ(Grid::serial_of(c), s);
    EXPECT_EQ(g.x_of(c), (s - 1) % 10);
    EXPECT_EQ(g.y_of(c), (s - 1) / 10);
    EXPECT_EQ(g.index(g.x_of(c), g.y_of(c)), c);
  }
  EXPECT_EQ(Grid::serial_of(g.index(0, 0)), 1);    // bottom-left
  EXPECT_EQ(Grid::serial_of(g.index(9, 0)), 10);   // bottom-right
  EXPECT_EQ(Grid::serial_of(g.index(0, 1)), 11);
  EXPECT_EQ(Grid::serial_of(g.index(9, 9)), 100);  // top-right
}

TEST(Grid, NonSquareNumbering) {
  const Grid g(7, 3);
  EXPECT_EQ(g.index(6, 2), 20);
  EXPECT_EQ(g.x_of(13), 6);
  EXPECT_EQ(g.y_of(13), 1);
}

TEST(Grid, SerialOffTheMapIsAnError) {
  const Grid g(4, 4);
  EXPECT_THROW(g.cell_of_serial(0), InvalidArgument);
  EXPECT_THROW(g.cell_of_serial(17), InvalidArgument);
  try {
    g.cell_of_serial(17, "goal");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "goal 17 is off the map (serials run from 1 to 16)");
  }
}

TEST(Grid, RequireFreeNamesTheObstacle) {
  const Grid g = test::drawn({"..", "#."});
  EXPECT_TRUE(g.blocked(0));
  EXPECT_EQ(g.obstacle_count(), 1);
  try {
    g.require_free(0, "start");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "start 1 (x=0, y=0) is an obstacle");
  }
  EXPECT_NO_THROW(g.require_free(3, "goal"));
}

TEST(Grid, SizeLimitsAreCheckedBeforeAllocating) {
  EXPECT_THROW(Grid(0, 5), InvalidArgument);
  EXPECT_THROW(Grid(5, -1), InvalidArgument);
  EXPECT_THROW(Grid::check_size(100000, 100000), InvalidArgument);
  EXPECT_THROW(Grid::check_size(max_grid_cells + 1, 1), InvalidArgument);
  EXPECT_NO_THROW(Grid::check_size(8192, 8192));
  EXPECT_THROW(Grid(3, 3, std::vector<std::uint8_t>(8)), InvalidArgument);
}

TEST(Grid, OffTheMapCountsAsBlocked) {
  const Grid g(3, 3);
  EXPECT_TRUE(g.blocked_at(-1, 0));
  EXPECT_TRUE(g.blocked_at(0, 3));
  EXPECT_FALSE(g.blocked_at(2, 2));
}
