// Glue between the two cores that do not include each other (doc/design.md, "Layers"): a scan of
// the simulator as the perception core takes it, with the laser's pose in the map frame. Its
// numbers are those a sensor_msgs/LaserScan carries (float32 angles and limits), so that an episode
// sees what planner_node sees over ROS (input_resolution.h).
#pragma once

#include <cmath>

#include "rrt_replanner/perception/obstacle_tracker.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/input_resolution.h"

namespace rrt_replanner::experiment {

// The scan of robot `robot`.
inline LaserScanData scanFromSimulation(Simulation& sim, const std::size_t robot = 0) {
  LaserScanData scan;
  scan.ranges = sim.scan(robot);
  const LaserParams& laser = sim.laser();
  scan.angle_min = static_cast<float>(laser.angleMin());
  scan.angle_increment = static_cast<float>(laser.angleIncrement());
  scan.range_min = static_cast<float>(laser.range_min);
  scan.range_max = static_cast<float>(laser.range_max);
  const Pose2 base = sim.robotPose(robot);
  const Eigen::Vector3d offset = sim.laserInBase(robot).translation();
  const Point2 sensor = apply(base, Point2{offset.x(), offset.y()});
  scan.sensor = atInputResolution(Pose2{sensor.x, sensor.y, base.yaw});
  scan.time = atStampResolution(sim.time());
  return scan;
}

}  // namespace rrt_replanner::experiment
