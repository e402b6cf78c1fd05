#include "rrt_replanner/navigation/cycle_context.h"

#include <stdexcept>

namespace rrt_replanner {

CycleContext::CycleContext(const CheckerSetup& setup, const Pose2& pose, const double now,
                           const Point2& goal, std::vector<Pose2> driving)
    : setup_(setup), pose_(pose), now_(now), goal_(goal), driving_(std::move(driving)) {
  if (!setup_.scene || !setup_.predictions) {
    throw std::invalid_argument("CycleContext needs a scene and a prediction source");
  }
}

const std::vector<MovingObstacleModel>& CycleContext::predictions(const bool grown) const {
  std::optional<std::vector<MovingObstacleModel>>& cached = grown ? grown_ : tight_;
  if (!cached) cached = setup_.predictions(grown);
  return *cached;
}

std::shared_ptr<const MotionChecker> CycleContext::sharedChecker(const Caution caution,
                                                                 const double speed_scale) const {
  for (const Entry& entry : checkers_) {
    if (entry.caution == caution && entry.speed_scale == speed_scale) return entry.checker;
  }
  CheckerParams params = setup_.params;
  if (caution != Caution::kFull) params.margin = 0.0;
  params.timing.linear_speed *= speed_scale;
  auto checker = std::make_shared<const MotionChecker>(
      setup_.scene, setup_.robot, predictions(caution != Caution::kTight), params);
  checkers_.push_back(Entry{caution, speed_scale, checker});
  return checker;
}

}  // namespace rrt_replanner
