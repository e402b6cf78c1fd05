// planner_node's static map, from wherever ~map_source says (planner_settings.h): the world
// file's, a map_server map file's, or each nav_msgs/OccupancyGrid that comes on `map`. The robot
// (its footprint, its goal) is the world file's, or without one the footprint of ~urdf.
#pragma once

#include <nav_msgs/OccupancyGrid.h>

#include <optional>

#include "planner_settings.h"
#include "rrt_replanner/world/occupancy_grid.h"

namespace rrt_replanner {

// The world file's, or an empty world with the robot of ~urdf. Throws std::runtime_error (a
// WorldFileError, a URDF error) naming the file.
World robotWorld(const PlannerSettings& settings);

// The world planner_node plans in from the start: `robot_world` itself, or on the map file;
// none when the map comes on the topic. Throws std::runtime_error naming the file.
std::optional<World> initialWorld(const World& robot_world, const PlannerSettings& settings);

// The message's grid; throws std::invalid_argument saying what is wrong with it.
OccupancyGrid toGrid(const nav_msgs::OccupancyGrid& msg);

}  // namespace rrt_replanner
