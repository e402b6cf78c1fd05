// Static maps as ROS hands them over (nav_msgs/OccupancyGrid, map_server), and what they become
// here: an arena at the grid's extent and boxes that cover exactly its occupied cells, the static
// part of a World that the swept checker, the tracker and the simulator take as they take a world
// file's walls and blocks.
//
// Cells are row-major from the grid's origin: cell (x, y) is cells[y * width + x], its outer
// corner at (x, y) * resolution in the grid's frame, whose pose in the map frame is `origin`.
// Values are nav_msgs': -1 unknown, 0..100 the probability of occupancy in percent.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rrt_replanner/world/geometry.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

struct OccupancyGrid {
  double resolution{0.0};  // m per cell side
  Pose2 origin;            // the grid frame (cell (0, 0)'s outer corner) in the map frame
  int width{0};            // cells along the grid's x
  int height{0};           // cells along the grid's y
  std::vector<std::int8_t> cells;

  std::int8_t at(const int x, const int y) const {
    return cells[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)];
  }
};

enum class UnknownCells { kFree, kOccupied };

// Which cells are obstacles.
struct GridRules {
  // map_server's default occupied_thresh (0.65): a map it loaded in scale mode reads as in
  // trinary mode, where occupied cells are 100.
  static constexpr int kOccupiedThreshold = 65;

  UnknownCells unknown{UnknownCells::kOccupied};

  bool occupied(const std::int8_t value) const {
    return value < 0 ? unknown == UnknownCells::kOccupied : value >= kOccupiedThreshold;
  }
};

// A rectangle of cells: [x0, x1) x [y0, y1).
struct CellRect {
  int x0{0}, x1{0}, y0{0}, y1{0};
};

// The largest grid taken, in cells: 4.2 km square at 5 cm, and a few hundred MB of cells at most.
constexpr long kMaxGridSide = 1L << 16;
constexpr long kMaxGridCells = 1L << 28;

// "" when the grid can be used, else what is wrong with it (one line): a resolution that is not
// a positive number, an origin that is not finite or over 1000 km out, sizes that are zero, too
// large (also over 1000 km) or do not match the cells, a value outside -1..100.
std::string gridProblem(const OccupancyGrid& grid);

// The occupied cells as disjoint rectangles, none holding a free cell: each row's runs of
// occupied cells, a run merged with the runs of the rows above that span the same columns. One
// pass over the cells; a block aligned with the grid is one rectangle.
std::vector<CellRect> occupiedRectangles(const OccupancyGrid& grid, const GridRules& rules);

// The static part of a World.
struct StaticMap {
  Arena arena;
  std::vector<OrientedBox> boxes;
};

// How high a map's obstacles stand when nothing says (for the simulator and its laser, which
// scans at the Husky's laser mount, well below).
constexpr double kMapObstacleHeight = 1.0;

// The grid's occupied cells as boxes `height` high, named "map_<i>". The arena is the grid's
// extent (axis-aligned in the map frame) with walls around it: outside the grid is no more free
// than an unknown cell. A grid whose origin has a yaw is bounded by four more boxes that fill
// the arena's corners outside it. Throws std::invalid_argument with gridProblem(grid).
StaticMap staticMapFromGrid(const OccupancyGrid& grid, const GridRules& rules, double height);

// The world with its static part (arena, walls, blocks) replaced by the map's.
World withStaticMap(World world, StaticMap map);

// The world's static part at `resolution`, over its arena and walls: a cell is occupied (100)
// when its centre lies in a wall or a block, else free (0). What a map_server user would draw.
OccupancyGrid rasterise(const World& world, double resolution);

}  // namespace rrt_replanner
