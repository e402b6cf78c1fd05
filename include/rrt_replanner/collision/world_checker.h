// Building a MotionChecker for a world file: its walls and blocks, and, when asked, its moving
// obstacles with their exact pose(t). One place for this, used by experiment, nodes and tests.
#pragma once

#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

std::vector<MovingObstacleModel> movingObstacleModels(const World& world);

enum class WorldObstacles { kStaticOnly, kWithMoving };

// The world's robot footprint unless `footprint` is given.
MotionChecker makeWorldChecker(const World& world, const CheckerParams& params,
                               WorldObstacles obstacles, const Footprint* footprint = nullptr);

}  // namespace rrt_replanner
