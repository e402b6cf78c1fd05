// Translations between planner_node's ROS messages and the planning core's types: poses from tf
// and odometry, laser scans into the tracker's LaserScanData, and the core's path, tree and
// tracked obstacles into nav_msgs and rviz markers (in `frame`, the global frame). No decisions
// here.
#pragma once

#include <nav_msgs/Path.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "pose_messages.h"
#include "rrt_replanner/perception/obstacle_tracker.h"
#include "rrt_replanner/planning/tree.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

// `sensor`: the laser's pose in the map frame at the scan's stamp.
LaserScanData toScanData(const sensor_msgs::LaserScan& scan, const Pose2& sensor);

nav_msgs::Path toPathMsg(const std::vector<Pose2>& path, const ros::Time& stamp,
                         const std::string& frame);

// Every edge of the tree as a LINE_LIST (an empty list for no tree).
visualization_msgs::Marker treeMarker(const Tree* tree, const ros::Time& stamp,
                                      const std::string& frame);

// For every tracked obstacle: its predicted footprint now (the box the checker uses), its
// velocity, and where the prediction takes it within `horizon` seconds from `now`.
visualization_msgs::MarkerArray obstacleMarkers(const std::vector<MovingObstacleModel>& predictions,
                                                double now, double horizon, const ros::Time& stamp,
                                                const std::string& frame);

}  // namespace rrt_replanner
