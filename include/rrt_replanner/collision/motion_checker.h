// The motion checker: is a pose valid, is an edge valid over a time interval, and if not, when is
// the first contact and with what. Static obstacles (walls, blocks) come from a StaticScene in an
// FCL broadphase; moving obstacles from trajectory sources (a world file's exact pose(t), or a
// tracker's prediction). Checks are continuous and conservative: they may report a contact that
// is not there (within the tolerances in CheckerParams), never miss one.
//
// Immutable after construction and safe to call from several threads.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rrt_replanner/collision/edge_motion.h"
#include "rrt_replanner/collision/static_scene.h"
#include "rrt_replanner/collision/swept_contact.h"
#include "rrt_replanner/world/footprint.h"
#include "rrt_replanner/world/trajectory.h"

namespace rrt_replanner {

enum class Narrowphase {
  kSeparatingAxes,  // exact planar separating-axis test of the swept hull (default, fast)
  kFclGjk,          // FCL's GJK (GST_INDEP) on the same hull as a convex prism (cross-check)
};

struct CheckerParams {
  double margin{0.1};              // m, added to every side of the robot's footprint
  EdgeTiming timing;               // speeds that time an edge when no t1 is given
  double time_tolerance{1e-3};     // s
  double max_leaf_rotation{0.02};  // rad
  double contact_epsilon{1e-6};    // m
  Narrowphase narrowphase{Narrowphase::kSeparatingAxes};
};

// What a check looks at. kMoving is for motions known to be free of the rest: a tree's edges,
// checked against walls and blocks when they were added, and checked again only against the
// latest predictions.
enum class Against {
  kEverything,  // the arena, walls, blocks and moving obstacles
  kStatic,      // what never moves: the arena, walls and blocks
  kMoving,      // the moving obstacles alone
};

struct MovingObstacleModel {
  std::string name;
  Footprint footprint;
  std::shared_ptr<const Trajectory> trajectory;
};

struct CheckResult {
  bool collides{false};
  double time_of_contact{std::numeric_limits<double>::quiet_NaN()};  // s, absolute
  std::string obstacle;  // a box's or moving obstacle's name; "arena" when outside the arena
};

class MotionChecker {
 public:
  MotionChecker(std::shared_ptr<const StaticScene> scene, const Footprint& robot_footprint,
                std::vector<MovingObstacleModel> moving_obstacles, const CheckerParams& params);

  // The footprint at `pose` at time t.
  CheckResult checkPose(const Pose2& pose, double t = 0.0) const;
  // The edge from `from` to `to` starting at t0, timed by params().timing.
  CheckResult checkEdge(const Pose2& from, const Pose2& to, double t0 = 0.0) const;
  // The same edge stretched over [t0, t1] (from == to: waiting there).
  CheckResult checkEdge(const Pose2& from, const Pose2& to, double t0, double t1) const;
  // Any motion.
  CheckResult checkMotion(const EdgeMotion& motion, Against against = Against::kEverything) const;
  // The edge timed from t0 against the moving obstacles alone (see Against::kMoving).
  CheckResult checkMovingEdge(const Pose2& from, const Pose2& to, double t0) const;
  // Edges against what never moves (the arena, walls and blocks), times from 0: what a goal's
  // validity and a tree that outlives the predictions (Dynamic RRT) are checked against.
  CheckResult checkStaticEdge(const Pose2& from, const Pose2& to) const;
  CheckResult checkStaticPose(const Pose2& pose) const { return checkStaticEdge(pose, pose); }
  // checkEdge(from, to, t0).collides and checkStaticEdge(from, to).collides, without the time
  // of contact, which the planners' free-or-not questions never use: they stop at the first proof
  // of contact. One proof comes before any sweep: an edge along which the disk inscribed in the
  // footprint (see collidesAtEveryYaw) meets a wall or a block collides, whatever its turns and
  // times, and a few distances per nearby box tell it, where the sweep of such an edge would
  // narrow down when it collides. Exact for the disk (the sweep counts contact within
  // contact_epsilon, far above the distance's rounding), so the answers are the same.
  bool edgeCollides(const Pose2& from, const Pose2& to, double t0) const;
  bool staticEdgeCollides(const Pose2& from, const Pose2& to) const;

  // Whether the disk inscribed in the robot's footprint (with the margin) about its origin, at p
  // at time t, meets something: then the footprint at p meets it at every yaw, and every motion
  // that starts at p at t collides. One distance per nearby obstacle instead of a swept check per
  // edge: a sampling planner drops a new point with it before checking the edges of its
  // neighbours. Exact for the disk, so never true when the footprint is free at some yaw.
  bool collidesAtEveryYaw(const Point2& p, double t, Against against = Against::kEverything) const;
  double edgeDuration(const Pose2& from, const Pose2& to) const {
    return EdgeMotion::naturalDuration(from, to, params_.timing);
  }
  const CheckerParams& params() const { return params_; }
  const StaticScene& scene() const { return *scene_; }
  const std::vector<MovingObstacleModel>& movingObstacles() const { return moving_; }
  // The robot's footprint with the margin.
  const Box2& robotRect() const { return robot_; }

 private:
  // How far a check goes: to the earliest contact (its time and obstacle), or to any.
  enum class Until { kFirstContact, kAnyContact };
  CheckResult check(const EdgeMotion& motion, Against against, Until until) const;
  // Contact with the static boxes, recorded in `result` (the earliest, or any).
  void checkStatic(const EdgeMotion& motion, Until until, CheckResult& result) const;
  // Whether the disk inscribed in the footprint, carried along the motion's phases, meets one of
  // the scene's `boxes`.
  bool diskMeetsAny(const EdgeMotion& motion, const std::vector<int>& boxes) const;
  void checkMoving(const EdgeMotion& motion, const MovingObstacleModel& obstacle,
                   CheckResult& result) const;
  // Bounds of everything the robot sweeps in the motion.
  Box2 sweptBounds(const EdgeMotion& motion) const;
  // At a corner of its path the obstacle turns on the spot, instantly: at that instant it may be
  // anywhere in the disk it turns in. The first corner (of `cuts`, the trajectory's breakpoints)
  // at which the robot's footprint meets that disk; NaN: none.
  double contactAtTurns(const EdgeMotion& motion, const Trajectory& trajectory,
                        const std::vector<double>& cuts, double obstacle_radius) const;
  // The motion walked in pieces where both the robot and the obstacle (footprint `shape`) move
  // linearly, the robot's phases cut at the obstacle's breakpoints, up to t_end: the first
  // contact; NaN: none.
  double contactInPieces(const EdgeMotion& motion, const Trajectory& trajectory,
                         const std::vector<double>& cuts, double t_end, const Box2& shape) const;
  void checkArena(const EdgeMotion& motion, CheckResult& result) const;

  std::shared_ptr<const StaticScene> scene_;
  std::vector<MovingObstacleModel> moving_;
  CheckerParams params_;
  Box2 robot_;
  double robot_radius_{0.0};
  double robot_inscribed_radius_{0.0};
  SweepSettings sweep_;
};

}  // namespace rrt_replanner
