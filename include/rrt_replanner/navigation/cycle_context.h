// What one control cycle of the navigation supervisor sees: the robot's pose, the time, the goal,
// the path it was driving, and the motion checkers against this cycle's predictions of the
// tracked obstacles. The checkers are built when a stage first asks for one (per caution and
// speed) and shared by every later stage of the cycle: the predictions come from the tracker's
// latest scan, which does not change within a cycle. One context per cycle, on one thread.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

// How strictly a path is checked, from the strictest. A robot that finds itself inside its safety
// margin (path following cut a corner) or inside an obstacle's grown prediction (it came close)
// plans its way out with less caution, and returns to full caution as soon as it is clear.
enum class Caution {
  kFull,      // the safety margin, predictions grown by their uncertainty
  kNoMargin,  // no margin
  kTight,     // no margin, predictions of the obstacles' own size
};

// The moving obstacles' predictions; `grown` by their uncertainty, else of their own size
// (ObstacleTracker::predictions).
using PredictionSource = std::function<std::vector<MovingObstacleModel>(bool grown)>;

// What a cycle's checkers are built from.
struct CheckerSetup {
  std::shared_ptr<const StaticScene> scene;
  Footprint robot;
  CheckerParams params;  // at full caution; timing at the robot's cruise speed
  PredictionSource predictions;
};

class CycleContext {
 public:
  // `driving`: the path the robot was following when the cycle began (empty: none).
  CycleContext(const CheckerSetup& setup, const Pose2& pose, double now, const Point2& goal,
               std::vector<Pose2> driving);
  CycleContext(const CycleContext&) = delete;
  CycleContext& operator=(const CycleContext&) = delete;

  const Pose2& pose() const { return pose_; }
  double now() const { return now_; }
  const Point2& goal() const { return goal_; }
  const std::vector<Pose2>& driving() const { return driving_; }

  // Paths checked with `caution`, timed at speed_scale times the cruise speed.
  const MotionChecker& checker(Caution caution, double speed_scale = 1.0) const {
    return *sharedChecker(caution, speed_scale);
  }
  // The same, for a planner that keeps it.
  std::shared_ptr<const MotionChecker> sharedChecker(Caution caution,
                                                     double speed_scale = 1.0) const;
  const std::vector<MovingObstacleModel>& predictions(bool grown) const;
  // How many checkers the cycle has built so far.
  size_t checkersBuilt() const { return checkers_.size(); }

 private:
  struct Entry {
    Caution caution;
    double speed_scale;
    std::shared_ptr<const MotionChecker> checker;
  };

  const CheckerSetup& setup_;
  const Pose2 pose_;
  const double now_;
  const Point2 goal_;
  const std::vector<Pose2> driving_;
  // Built on demand by the const accessors: what the cycle sees does not change.
  mutable std::vector<Entry> checkers_;
  mutable std::optional<std::vector<MovingObstacleModel>> grown_, tight_;
};

}  // namespace rrt_replanner
