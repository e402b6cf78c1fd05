// Occupancy grids into rectangles and static maps, and worlds into grids.
#include <gtest/gtest.h>

#include <random>

#include "rrt_replanner/world/occupancy_grid.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

OccupancyGrid emptyGrid(const int width, const int height, const double resolution = 0.1) {
  OccupancyGrid grid;
  grid.resolution = resolution;
  grid.width = width;
  grid.height = height;
  grid.cells.assign(static_cast<size_t>(width) * height, 0);
  return grid;
}

void fill(OccupancyGrid& grid, const CellRect& r, const std::int8_t value) {
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) grid.cells[static_cast<size_t>(y) * grid.width + x] = value;
  }
}

// Every occupied cell in exactly one rectangle, no free cell in any.
void expectExactCover(const OccupancyGrid& grid, const GridRules& rules,
                      const std::vector<CellRect>& rects) {
  std::vector<int> covered(grid.cells.size(), 0);
  for (const CellRect& r : rects) {
    ASSERT_TRUE(r.x0 >= 0 && r.x0 < r.x1 && r.x1 <= grid.width);
    ASSERT_TRUE(r.y0 >= 0 && r.y0 < r.y1 && r.y1 <= grid.height);
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) ++covered[static_cast<size_t>(y) * grid.width + x];
    }
  }
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const int expected = rules.occupied(grid.at(x, y)) ? 1 : 0;
      ASSERT_EQ(covered[static_cast<size_t>(y) * grid.width + x], expected) << x << ", " << y;
    }
  }
}

}  // namespace

TEST(OccupancyGrid, BlocksAlignedWithTheGridAreOneRectangleEach) {
  OccupancyGrid grid = emptyGrid(40, 30);
  fill(grid, CellRect{2, 10, 3, 9}, 100);
  fill(grid, CellRect{12, 20, 3, 9}, 100);  // the same rows, other columns
  fill(grid, CellRect{5, 35, 20, 22}, 100);
  const std::vector<CellRect> rects = occupiedRectangles(grid, GridRules{});
  EXPECT_EQ(rects.size(), 3u);
  expectExactCover(grid, GridRules{}, rects);
}

TEST(OccupancyGrid, RandomGridsAreCoveredExactly) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> value(-1, 100);
  for (int trial = 0; trial < 20; ++trial) {
    OccupancyGrid grid = emptyGrid(37, 23);
    for (std::int8_t& cell : grid.cells) cell = static_cast<std::int8_t>(value(rng));
    for (const UnknownCells unknown : {UnknownCells::kFree, UnknownCells::kOccupied}) {
      const GridRules rules{unknown};
      expectExactCover(grid, rules, occupiedRectangles(grid, rules));
    }
  }
}

TEST(OccupancyGrid, UnknownCellsFollowTheRuleAndThresholdsHold) {
  OccupancyGrid grid = emptyGrid(3, 1);
  grid.cells = {-1, 64, 65};
  EXPECT_EQ(occupiedRectangles(grid, GridRules{UnknownCells::kFree}).size(), 1u);
  const std::vector<CellRect> occupied = occupiedRectangles(grid, GridRules{});
  ASSERT_EQ(occupied.size(), 2u);
  expectExactCover(grid, GridRules{}, occupied);
}

TEST(OccupancyGrid, StaticMapIsTheGridsExtentAndItsCells) {
  OccupancyGrid grid = emptyGrid(20, 10, 0.5);
  grid.origin = Pose2{3.0, -2.0, 0.0};
  fill(grid, CellRect{4, 6, 2, 3}, 100);
  const StaticMap map = staticMapFromGrid(grid, GridRules{}, 1.5);
  ASSERT_EQ(map.boxes.size(), 1u);
  EXPECT_EQ(map.boxes[0].name, "map_0");
  EXPECT_NEAR(map.boxes[0].center.x, 3.0 + 2.5, 1e-12);
  EXPECT_NEAR(map.boxes[0].center.y, -2.0 + 1.25, 1e-12);
  EXPECT_NEAR(map.boxes[0].size_x, 1.0, 1e-12);
  EXPECT_NEAR(map.boxes[0].size_y, 0.5, 1e-12);
  EXPECT_EQ(map.boxes[0].height, 1.5);
  const Box2 interior = map.arena.interior();
  EXPECT_NEAR(interior.min_x, 3.0, 1e-12);
  EXPECT_NEAR(interior.max_x, 13.0, 1e-12);
  EXPECT_NEAR(interior.min_y, -2.0, 1e-12);
  EXPECT_NEAR(interior.max_y, 3.0, 1e-12);
}

TEST(OccupancyGrid, ARotatedGridLeavesNothingOutsideItFree) {
  OccupancyGrid grid = emptyGrid(30, 10, 0.2);
  grid.origin = Pose2{1.0, 2.0, 0.5};
  const StaticMap map = staticMapFromGrid(grid, GridRules{}, 1.0);
  const Box2 interior = map.arena.interior();
  const Transform2 placement(grid.origin);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(interior.min_x, interior.max_x);
  std::uniform_real_distribution<double> y(interior.min_y, interior.max_y);
  int inside = 0;
  for (int i = 0; i < 5000; ++i) {
    const Point2 p{x(rng), y(rng)};
    const Point2 local = placement.applyInverse(p);
    const bool in_grid = local.x > 0.0 && local.x < 6.0 && local.y > 0.0 && local.y < 2.0;
    bool in_box = false;
    for (const OrientedBox& box : map.boxes) in_box = in_box || box.contains(p);
    EXPECT_NE(in_grid, in_box) << p.x << ", " << p.y;
    inside += in_grid;
  }
  EXPECT_GT(inside, 100);
}

TEST(OccupancyGrid, BadGridsAreNamed) {
  const auto problem = [](OccupancyGrid grid) { return gridProblem(grid); };
  EXPECT_EQ(problem(emptyGrid(2, 2)), "");
  OccupancyGrid bad = emptyGrid(2, 2);
  bad.resolution = 0.0;
  EXPECT_NE(problem(bad).find("resolution"), std::string::npos);
  bad = emptyGrid(2, 2);
  bad.cells.pop_back();
  EXPECT_NE(problem(bad).find("not width x height"), std::string::npos);
  bad = emptyGrid(2, 2);
  bad.cells[1] = 101;
  EXPECT_NE(problem(bad).find("101"), std::string::npos);
  bad = emptyGrid(2, 2);
  bad.origin.x = NAN;
  EXPECT_NE(problem(bad).find("origin"), std::string::npos);
  bad.origin.x = 1e308;  // where the grid's extent would round to nothing
  EXPECT_NE(problem(bad).find("1000 km"), std::string::npos);
  bad = emptyGrid(1, 1);
  bad.width = 1 << 20;
  bad.height = 1 << 20;
  EXPECT_NE(problem(bad).find("larger"), std::string::npos);
  EXPECT_THROW(staticMapFromGrid(bad, GridRules{}, 1.0), std::invalid_argument);
}

TEST(OccupancyGrid, TheReportWorldRasterisesIntoItsWallsAndBlocks) {
  const World world = loadWorld(kWorlds + "report_static.yaml");
  const OccupancyGrid grid = rasterise(world, 0.05);
  EXPECT_EQ(grid.width, 620);
  EXPECT_EQ(grid.height, 620);
  const std::vector<CellRect> rects = occupiedRectangles(grid, GridRules{});
  expectExactCover(grid, GridRules{}, rects);
  // Four walls (north and south span the corners) and seven blocks on the grid's lines.
  EXPECT_EQ(rects.size(), 4u + world.blocks.size());
  // Every cell centre is occupied exactly when it lies in a wall or block.
  std::vector<OrientedBox> boxes = world.walls();
  boxes.insert(boxes.end(), world.blocks.begin(), world.blocks.end());
  for (int y = 0; y < grid.height; y += 7) {
    for (int x = 0; x < grid.width; x += 3) {
      const Point2 centre{grid.origin.x + (x + 0.5) * 0.05, grid.origin.y + (y + 0.5) * 0.05};
      bool in_box = false;
      for (const OrientedBox& box : boxes) in_box = in_box || box.contains(centre);
      ASSERT_EQ(grid.at(x, y) == 100, in_box) << x << ", " << y;
    }
  }
}
