#include "rrt_replanner/world/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rrt_replanner {
namespace {

// Walls around a map's extent, as thick as the package's worlds' walls: the laser and the
// simulator need something there, the checker already keeps the robot inside the extent.
constexpr double kMapWallThickness = 0.5;
constexpr double kMaxExtent = 1e6;  // m

// The runs of occupied cells in row y, in order.
void occupiedRuns(const OccupancyGrid& grid, const GridRules& rules, const int y,
                  std::vector<CellRect>& runs) {
  runs.clear();
  int x = 0;
  while (x < grid.width) {
    while (x < grid.width && !rules.occupied(grid.at(x, y))) ++x;
    if (x == grid.width) break;
    const int x0 = x;
    while (x < grid.width && rules.occupied(grid.at(x, y))) ++x;
    runs.push_back(CellRect{x0, x, y, y + 1});
  }
}

// The box over the cells of `rect`, placed with the grid.
OrientedBox cellBox(const OccupancyGrid& grid, const Transform2& placement, const double x0,
                    const double x1, const double y0, const double y1, const double height) {
  const Point2 center =
      placement.apply(Point2{0.5 * (x0 + x1) * grid.resolution, 0.5 * (y0 + y1) * grid.resolution});
  return OrientedBox{"", Pose2{center.x, center.y, grid.origin.yaw}, (x1 - x0) * grid.resolution,
                     (y1 - y0) * grid.resolution, height};
}

// The axis-aligned extent of the grid in the map frame.
Box2 gridExtent(const OccupancyGrid& grid, const Transform2& placement) {
  const double w = grid.width * grid.resolution, h = grid.height * grid.resolution;
  const Point2 corners[4] = {placement.apply(Point2{0.0, 0.0}), placement.apply(Point2{w, 0.0}),
                             placement.apply(Point2{w, h}), placement.apply(Point2{0.0, h})};
  return Box2::bounding(corners, 4);
}

// Four boxes around a rotated grid, in cells, reaching as far as the grid's diagonal: together
// with the grid they cover its axis-aligned extent.
std::vector<OrientedBox> outsideOfRotatedGrid(const OccupancyGrid& grid,
                                              const Transform2& placement, const double height) {
  const double w = grid.width, h = grid.height, d = std::hypot(w, h);
  return {cellBox(grid, placement, -d, w + d, -d, 0.0, height),
          cellBox(grid, placement, -d, w + d, h, h + d, height),
          cellBox(grid, placement, -d, 0.0, 0.0, h, height),
          cellBox(grid, placement, w, w + d, 0.0, h, height)};
}

}  // namespace

std::string gridProblem(const OccupancyGrid& grid) {
  if (!(grid.resolution > 0.0) || !std::isfinite(grid.resolution)) {
    return "resolution must be a positive number";
  }
  if (!isFinite(grid.origin)) return "origin must be finite";
  // Farther out, a double no longer resolves a cell's edges (the extent of a grid at 1e308 m is
  // 0): a map is metres to kilometres across, near its frame's origin.
  if (std::abs(grid.origin.x) > kMaxExtent || std::abs(grid.origin.y) > kMaxExtent) {
    return "origin is more than 1000 km from the map frame's origin";
  }
  if (grid.width < 1 || grid.height < 1) return "width and height must be positive";
  if (grid.width > kMaxGridSide || grid.height > kMaxGridSide ||
      static_cast<long>(grid.width) * grid.height > kMaxGridCells) {
    return "a " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
           " grid is larger than the " + std::to_string(kMaxGridCells) + " cells taken";
  }
  if (grid.cells.size() != static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height)) {
    return "has " + std::to_string(grid.cells.size()) + " cells, not width x height";
  }
  const double extent = std::max(grid.width, grid.height) * grid.resolution;
  if (!std::isfinite(extent) || extent > kMaxExtent) return "extent is larger than 1000 km";
  for (const std::int8_t value : grid.cells) {
    if (value < -1 || value > 100) {
      return "cell value " + std::to_string(value) + " is not -1 (unknown) or 0..100";
    }
  }
  return "";
}

std::vector<CellRect> occupiedRectangles(const OccupancyGrid& grid, const GridRules& rules) {
  std::vector<CellRect> done, open, next, runs;
  for (int y = 0; y < grid.height; ++y) {
    occupiedRuns(grid, rules, y, runs);
    // Both lists are ordered by x0: a run extends the open rectangle over the same columns.
    next.clear();
    size_t i = 0;
    for (const CellRect& run : runs) {
      while (i < open.size() && open[i].x0 < run.x0) done.push_back(open[i++]);
      if (i < open.size() && open[i].x0 == run.x0 && open[i].x1 == run.x1) {
        next.push_back(open[i++]);
        next.back().y1 = y + 1;
      } else {
        next.push_back(run);
      }
    }
    while (i < open.size()) done.push_back(open[i++]);
    open.swap(next);
  }
  done.insert(done.end(), open.begin(), open.end());
  return done;
}

StaticMap staticMapFromGrid(const OccupancyGrid& grid, const GridRules& rules,
                            const double height) {
  const std::string problem = gridProblem(grid);
  if (!problem.empty()) throw std::invalid_argument(problem);
  if (!(height > 0.0) || !std::isfinite(height)) {
    throw std::invalid_argument("obstacle height must be a positive number");
  }
  const Transform2 placement(grid.origin);
  StaticMap map;
  for (const CellRect& r : occupiedRectangles(grid, rules)) {
    map.boxes.push_back(cellBox(grid, placement, r.x0, r.x1, r.y0, r.y1, height));
  }
  if (grid.origin.yaw != 0.0) {
    for (OrientedBox& box : outsideOfRotatedGrid(grid, placement, height)) {
      map.boxes.push_back(std::move(box));
    }
  }
  for (size_t i = 0; i < map.boxes.size(); ++i) map.boxes[i].name = "map_" + std::to_string(i);
  const Box2 extent = gridExtent(grid, placement);
  map.arena =
      Arena{extent.length(), extent.width(), kMapWallThickness, height,
            Point2{0.5 * (extent.min_x + extent.max_x), 0.5 * (extent.min_y + extent.max_y)}};
  return map;
}

World withStaticMap(World world, StaticMap map) {
  world.arena = map.arena;
  world.blocks = std::move(map.boxes);
  return world;
}

OccupancyGrid rasterise(const World& world, const double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("resolution must be a positive number");
  }
  const Box2 extent = world.arena.interior().grown(world.arena.wall_thickness);
  OccupancyGrid grid;
  grid.resolution = resolution;
  grid.origin = Pose2{extent.min_x, extent.min_y, 0.0};
  // Whole cells over the extent; a last cell that only a rounding error asks for is none.
  grid.width = static_cast<int>(std::ceil(extent.length() / resolution - 1e-6));
  grid.height = static_cast<int>(std::ceil(extent.width() / resolution - 1e-6));
  if (static_cast<long>(grid.width) * grid.height > kMaxGridCells) {
    throw std::invalid_argument("the world at this resolution is more than " +
                                std::to_string(kMaxGridCells) + " cells");
  }
  grid.cells.assign(static_cast<size_t>(grid.width) * grid.height, 0);
  std::vector<OrientedBox> boxes = world.walls();
  boxes.insert(boxes.end(), world.blocks.begin(), world.blocks.end());
  const auto cell = [&](const double v, const double origin, const int count) {
    return std::clamp(static_cast<int>(std::floor((v - origin) / resolution)), 0, count - 1);
  };
  for (const OrientedBox& box : boxes) {
    const Box2 b = box.bounds();
    for (int y = cell(b.min_y, extent.min_y, grid.height);
         y <= cell(b.max_y, extent.min_y, grid.height); ++y) {
      for (int x = cell(b.min_x, extent.min_x, grid.width);
           x <= cell(b.max_x, extent.min_x, grid.width); ++x) {
        const Point2 centre{extent.min_x + (x + 0.5) * resolution,
                            extent.min_y + (y + 0.5) * resolution};
        if (box.contains(centre)) grid.cells[static_cast<size_t>(y) * grid.width + x] = 100;
      }
    }
  }
  return grid;
}

}  // namespace rrt_replanner
