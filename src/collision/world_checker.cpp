#include "rrt_replanner/collision/world_checker.h"

namespace rrt_replanner {

std::vector<MovingObstacleModel> movingObstacleModels(const World& world) {
  std::vector<MovingObstacleModel> models;
  for (const MovingObstacle& obstacle : world.moving_obstacles) {
    models.push_back(MovingObstacleModel{obstacle.name, obstacle.footprint, obstacle.trajectory});
  }
  return models;
}

MotionChecker makeWorldChecker(const World& world, const CheckerParams& params,
                               const WorldObstacles obstacles, const Footprint* footprint) {
  return MotionChecker(std::make_shared<const StaticScene>(world),
                       footprint != nullptr ? *footprint : world.robot().footprint,
                       obstacles == WorldObstacles::kWithMoving
                           ? movingObstacleModels(world)
                           : std::vector<MovingObstacleModel>{},
                       params);
}

}  // namespace rrt_replanner
