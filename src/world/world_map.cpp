#include "world_map.h"

#include <filesystem>

#include "rrt_replanner/world/map_file.h"

namespace rrt_replanner {

StaticMap readWorldMap(const FieldReader& reader, const YAML::Node& node) {
  reader.expectMap(node, "map", {"file", "unknown", "height"});
  const YAML::Node file = reader.require(node, "file", "map");
  std::filesystem::path path(reader.text(file, "map.file"));
  if (path.is_relative()) path = std::filesystem::path(reader.file()).parent_path() / path;
  GridRules rules;
  if (node["unknown"]) {
    rules.unknown = readChoice<UnknownCells>(
        reader, node["unknown"], "map.unknown",
        {{"free", UnknownCells::kFree}, {"occupied", UnknownCells::kOccupied}});
  }
  const double height =
      node["height"] ? reader.positive(node["height"], "map.height") : kMapObstacleHeight;
  OccupancyGrid grid;
  try {
    grid = loadMapFile(path.string());
  } catch (const WorldFileError& error) {
    reader.fail(file, "map.file", error.what());
  }
  return staticMapFromGrid(grid, rules, height);
}

}  // namespace rrt_replanner
