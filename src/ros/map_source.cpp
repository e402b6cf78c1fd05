#include "map_source.h"

#include <tf2/utils.h>

#include <stdexcept>

#include "rrt_replanner/world/map_file.h"
#include "rrt_replanner/world/urdf_footprint.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner {

World robotWorld(const PlannerSettings& settings) {
  if (!settings.world.empty()) return loadWorld(settings.world);
  World world;
  world.name = "map";
  RobotSpec robot;
  robot.name = "robot";
  robot.urdf_file = settings.urdf;
  robot.footprint = footprintFromUrdf(settings.urdf);
  world.robots = {robot};
  return world;
}

std::optional<World> initialWorld(const World& robot_world, const PlannerSettings& settings) {
  switch (settings.map_source) {
    case MapSource::kWorld:
      return robot_world;
    case MapSource::kFile:
      return withStaticMap(
          robot_world, staticMapFromGrid(loadMapFile(settings.map_file),
                                         GridRules{settings.unknown_cells}, kMapObstacleHeight));
    case MapSource::kTopic:
      break;
  }
  return std::nullopt;
}

OccupancyGrid toGrid(const nav_msgs::OccupancyGrid& msg) {
  const geometry_msgs::Pose& origin = msg.info.origin;
  OccupancyGrid grid;
  grid.resolution = msg.info.resolution;
  grid.origin = Pose2{origin.position.x, origin.position.y, tf2::getYaw(origin.orientation)};
  grid.width = static_cast<int>(std::min<uint32_t>(msg.info.width, kMaxGridSide + 1));
  grid.height = static_cast<int>(std::min<uint32_t>(msg.info.height, kMaxGridSide + 1));
  grid.cells = msg.data;
  const std::string problem = gridProblem(grid);
  if (!problem.empty()) throw std::invalid_argument(problem);
  return grid;
}

}  // namespace rrt_replanner
