// The `map:` entry of a world file, which takes the static world from a map_server map file
// instead of `arena` and `blocks`:
//   map: {file: maps/office.yaml, unknown: occupied, height: 1.0}
// `file` relative to the world file's folder (or absolute); `unknown` free or occupied (default
// occupied: a planner does not drive where nobody has looked); `height` of the obstacles in m
// (default kMapObstacleHeight, 1 m), for the simulator and its laser.
#pragma once

#include "field_reader.h"
#include "rrt_replanner/world/occupancy_grid.h"

namespace rrt_replanner {

StaticMap readWorldMap(const FieldReader& reader, const YAML::Node& node);

}  // namespace rrt_replanner
