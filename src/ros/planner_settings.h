// What planner_node runs with, in one place: read from its private parameters, published once
// (latched) on /planner/config so that a recording of the run says how it was configured, and
// read back from that message by `experiment replay`, which builds the same RosReplanner.
#pragma once

#include <ros/node_handle.h>
#include <rrt_replanner/PlannerConfig.h>

#include <string>

#include "rrt_replanner/navigation/supervisor.h"
#include "rrt_replanner/world/occupancy_grid.h"

namespace rrt_replanner {

// Where planner_node's static map comes from (~map_source).
enum class MapSource {
  kWorld,  // "world": the world file's arena and blocks, or its map
  kFile,   // "file": a map_server map file, ~map_file
  kTopic,  // "topic": nav_msgs/OccupancyGrid on `map`, latched, as map_server publishes it
};

struct PlannerSettings {
  std::string world;  // the world file (~world), absolute; optional unless the map is the world's
                      // or its goal is used
  MapSource map_source{MapSource::kWorld};
  std::string map_file;                                 // ~map_file, absolute
  UnknownCells unknown_cells{UnknownCells::kOccupied};  // ~unknown_cells: free or occupied
  std::string urdf;  // ~urdf: the robot's footprint when there is no world file
  // The parameters planner_node reads; the core's defaults for the rest.
  SupervisorParams supervisor;
  unsigned long seed{0};
  double control_rate{20.0};  // Hz
  bool use_world_goal{false};
  bool lockstep{false};
  // Which of the world's robots this planner drives (~robot, a World::robots name; "": the only
  // one, or in a world of several the one whose namespace the node runs in).
  std::string robot;
  // s a goal's searches may find no path before the goal aborts (~planner_patience; 0: for ever).
  double planner_patience{0.0};

  // Throws std::invalid_argument naming the first bad parameter (as ~name). The rest is
  // validated by the core (PlannerParams::validate, Supervisor).
  void validate() const;
  double controlPeriod() const { return 1.0 / control_rate; }
};

// From the private parameters, defaults filled in; throws std::invalid_argument for a missing
// ~world or ~map_file, or a bad value.
PlannerSettings readPlannerSettings(const ros::NodeHandle& pnh);

// The index in world.robots of the robot that `settings.robot` names, or without a name the
// world's only robot, or the one whose namespace ends `node_namespace` (the node's, as
// ros::this_node::getNamespace gives it). Throws std::invalid_argument saying which robots there
// are when none fits.
std::size_t robotIndex(const World& world, const PlannerSettings& settings,
                       const std::string& node_namespace);

rrt_replanner::PlannerConfig toConfigMsg(const PlannerSettings& settings);
// Throws std::invalid_argument for a bad value.
PlannerSettings fromConfigMsg(const rrt_replanner::PlannerConfig& msg);

}  // namespace rrt_replanner
