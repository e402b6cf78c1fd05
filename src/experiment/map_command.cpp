// experiment map: a world's static part (arena, walls, blocks) written as a map_server map, for
// a user moving to map_server: the YAML and, next to it, a PGM of the same stem.
#include <iostream>

#include "arguments.h"
#include "commands.h"
#include "json_writer.h"
#include "rrt_replanner/world/map_file.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner::experiment {

int runMap(const std::vector<std::string>& args) {
  const Arguments a(args, {"world", "resolution", "out"});
  const World world = loadWorld(a.text("world"));
  const double resolution = a.number("resolution", 0.05);
  if (!(resolution > 0.0)) throw UsageError("--resolution must be positive");
  const std::string out = a.text("out");
  OccupancyGrid grid;
  try {
    grid = rasterise(world, resolution);
  } catch (const std::invalid_argument& error) {
    throw UsageError(a.text("world") + ": " + error.what());
  }
  writeMapFile(grid, out);
  const GridRules rules;
  std::cout << JsonObject()
                   .add("map", out)
                   .add("width", grid.width)
                   .add("height", grid.height)
                   .add("resolution", grid.resolution)
                   .addRaw("origin", "[" + JsonObject::number(grid.origin.x) + ", " +
                                         JsonObject::number(grid.origin.y) + ", 0]")
                   .add("rectangles", static_cast<long>(occupiedRectangles(grid, rules).size()))
                   .str()
            << std::endl;
  return 0;
}

}  // namespace rrt_replanner::experiment
