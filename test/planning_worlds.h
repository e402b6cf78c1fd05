// What the planning tests build their checks on: an empty walled arena, the robot's footprint,
// and obstacles standing or driving at constant velocity.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/world/constant_velocity_trajectory.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner {

// 20 x 20 m inside its walls, start (-8, 0), goal (8, 0).
inline World emptyWorld() {
  return parseWorld(
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [-8.0, 0.0, 0.0], goal: [8.0, 0.0, 0.0]}\n",
      "t.yaml");
}

// With the checker's default margin of 0.1 m, 1.2 x 0.9 m.
inline const Footprint kRobot = Footprint::centered(1.0, 0.7);

// An obstacle of `size` standing at (x, y), or driving with `velocity` from there at t = 0.
inline MovingObstacleModel obstacle(const std::string& name, const double x, const double y,
                                    const double size, const Point2& velocity = {0.0, 0.0}) {
  return MovingObstacleModel{
      name, Footprint::centered(size, size),
      std::make_shared<const ConstantVelocityTrajectory>(Point2{x, y}, velocity, 0.0)};
}

inline std::shared_ptr<const MotionChecker> checkerWith(const World& world,
                                                        std::vector<MovingObstacleModel> moving) {
  return std::make_shared<const MotionChecker>(std::make_shared<const StaticScene>(world), kRobot,
                                               std::move(moving), CheckerParams{});
}

}  // namespace rrt_replanner
