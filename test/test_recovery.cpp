// The recovery behaviours (navigation/recovery/), each on its own against a checker built here: a
// 20 x 20 arena, blocks where a case needs them, and hand-made constant-velocity predictions of a
// Husky-sized obstacle. The robot stands at the origin facing east (x), 1.0 x 0.68 m.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rrt_replanner/navigation/recovery/back_off.h"
#include "rrt_replanner/navigation/recovery/escape.h"
#include "rrt_replanner/navigation/recovery/go_on.h"
#include "rrt_replanner/navigation/recovery/unstick.h"
#include "rrt_replanner/planning/path_check.h"
#include "rrt_replanner/world/constant_velocity_trajectory.h"

using namespace rrt_replanner;

namespace {

using Kind = ReplanReason::Kind;

const Pose2 kOrigin{0.0, 0.0, 0.0};
const Point2 kGoal{8.0, 8.0};
constexpr double kHorizon = 8.0;

// An obstacle of the Husky's size at `at` at time 0, driving at `velocity`.
MovingObstacleModel obstacle(const Point2& at, const Point2& velocity) {
  return MovingObstacleModel{"m", Footprint::centered(1.0, 0.68),
                             std::make_shared<const ConstantVelocityTrajectory>(at, velocity, 0.0)};
}

// A block of `size_x` x 2 m centred at (x, 0).
OrientedBox block(const double x, const double size_x = 1.0) {
  return OrientedBox{"block", Pose2{x, 0.0, 0.0}, size_x, 2.0, 1.0};
}

CheckerSetup world(const std::vector<OrientedBox>& blocks,
                   const std::vector<MovingObstacleModel>& moving) {
  CheckerParams params;
  params.timing.linear_speed = 1.0;
  return CheckerSetup{std::make_shared<const StaticScene>(Arena{20.0, 20.0, 0.5, 1.0, {}}, blocks),
                      Footprint::centered(1.0, 0.68), params, [moving](bool) { return moving; }};
}

// Whether the robot can stand at `pose` from t for `seconds`.
bool safeToWait(const CycleContext& context, const Pose2& pose, const double t,
                const double seconds) {
  return !context.checker(Caution::kTight).checkEdge(pose, pose, t, t + seconds).collides;
}

// Coming head-on along the robot's x axis: reaches the standing robot in 2.5 s.
const MovingObstacleModel kHeadOn = obstacle({3.5, 0.0}, {-1.0, 0.0});
// Crossing from the south along x = 0: reaches it in about 2.5 s.
const MovingObstacleModel kCrossing = obstacle({0.0, -3.35}, {0.0, 1.0});

}  // namespace

TEST(Escape, ProposesAPoseToWaitAtOutOfTheWay) {
  const CheckerSetup setup = world({}, {kHeadOn});
  const CycleContext context(setup, kOrigin, 0.0, kGoal, {});
  std::mt19937_64 rng(1);
  const RecoveryParams params;
  const std::optional<Manoeuvre> escape = Escape(params, kHorizon, rng).propose(context);
  ASSERT_TRUE(escape);
  EXPECT_EQ(escape->kind, Kind::kEscape);
  ASSERT_EQ(escape->path.size(), 2u);
  const Pose2 from = escape->path[0], there = escape->path[1];
  EXPECT_EQ(from.x, kOrigin.x);
  EXPECT_EQ(from.y, kOrigin.y);
  EXPECT_GT(escape->distance, 0.0);
  EXPECT_LE(escape->distance, params.escape.radius);
  EXPECT_NEAR(std::hypot(there.x, there.y), escape->distance, 1e-9);
  EXPECT_NEAR(there.yaw, std::atan2(there.y, there.x), 1e-9) << "heading along the way there";
  // The way there is free, and the robot can wait there (out of the lane) at least the wait.
  const MotionChecker& checker = context.checker(Caution::kTight);
  EXPECT_FALSE(checker.checkEdge(from, there, 0.0).collides);
  EXPECT_TRUE(safeToWait(context, there, checker.edgeDuration(from, there), params.wait));
}

TEST(Escape, DeclinesWhenStandingIsSafeOrNoPoseIsSampled) {
  std::mt19937_64 rng(1);
  const RecoveryParams params;
  {
    SCOPED_TRACE("nothing coming: standing is safe, and no sample is drawn");
    const CheckerSetup setup = world({}, {obstacle({8.0, 8.0}, {0.0, 0.0})});
    const CycleContext context(setup, kOrigin, 0.0, kGoal, {});
    EXPECT_FALSE(Escape(params, kHorizon, rng).propose(context));
    EXPECT_EQ(rng, std::mt19937_64(1));
  }
  {
    SCOPED_TRACE("something coming, no candidates");
    const CheckerSetup setup = world({}, {kHeadOn});
    const CycleContext context(setup, kOrigin, 0.0, kGoal, {});
    RecoveryParams none = params;
    none.escape.candidates = 0;
    EXPECT_FALSE(Escape(none, kHorizon, rng).propose(context));
  }
}

TEST(GoOn, ProposesThePathItWasDrivingWhenThatLeavesTheLaneInTime) {
  const CheckerSetup setup = world({}, {kCrossing});
  const std::vector<Pose2> driving{{-1.0, 0.0, 0.0}, {6.0, 0.0, 0.0}};
  const CycleContext context(setup, kOrigin, 0.0, kGoal, driving);
  const RecoveryParams params;
  ASSERT_FALSE(safeToWait(context, kOrigin, 0.0, params.wait)) << "the case is a real one";
  const std::optional<Manoeuvre> go_on = GoOn(params, kHorizon, FollowerParams{}).propose(context);
  ASSERT_TRUE(go_on);
  EXPECT_EQ(go_on->kind, Kind::kGoOn);
  ASSERT_EQ(go_on->path.size(), driving.size());
  EXPECT_EQ(go_on->path.back().x, driving.back().x);
  // Driving on east, the robot is out of the crossing lane before the obstacle comes.
  const PathContact contact =
      firstContactOnPath(context.checker(Caution::kTight), kOrigin, 0.0, go_on->path, 1, kHorizon);
  EXPECT_FALSE(contact.result.collides && contact.result.time_of_contact < params.wait);
}

TEST(GoOn, DeclinesWithoutAPathWhenStandingIsSafeOrTheWayOnIsNot) {
  const RecoveryParams params;
  GoOn go_on(params, kHorizon, FollowerParams{});
  const std::vector<Pose2> east{{-1.0, 0.0, 0.0}, {6.0, 0.0, 0.0}};
  {
    SCOPED_TRACE("no path was being driven");
    const CheckerSetup setup = world({}, {kCrossing});
    EXPECT_FALSE(go_on.propose(CycleContext(setup, kOrigin, 0.0, kGoal, {})));
  }
  {
    SCOPED_TRACE("standing is safe");
    const CheckerSetup setup = world({}, {});
    EXPECT_FALSE(go_on.propose(CycleContext(setup, kOrigin, 0.0, kGoal, east)));
  }
  {
    SCOPED_TRACE("the obstacle comes down the path");
    const CheckerSetup setup = world({}, {kHeadOn});
    EXPECT_FALSE(go_on.propose(CycleContext(setup, kOrigin, 0.0, kGoal, east)));
  }
}

TEST(Unstick, BacksOffABlockAtItsNoseAndDrivesOffOneAtItsTail) {
  const RecoveryParams params;
  Unstick unstick(params);
  for (const double side : {1.0, -1.0}) {
    SCOPED_TRACE(side > 0.0 ? "block touching the front" : "block touching the back");
    const CheckerSetup setup = world({block(side * 1.0)}, {});  // a face at x = +-0.5
    const CycleContext context(setup, kOrigin, 0.0, kGoal, {});
    const std::optional<Manoeuvre> manoeuvre = unstick.propose(context);
    ASSERT_TRUE(manoeuvre);
    EXPECT_EQ(manoeuvre->kind, Kind::kUnstick);
    EXPECT_FALSE(manoeuvre->followsPath());
    EXPECT_EQ(manoeuvre->linear, -side * params.unstick.speed) << "away from the block";
    EXPECT_EQ(manoeuvre->distance, params.unstick.distance);
    const Pose2 there{-side * manoeuvre->distance, 0.0, 0.0};
    EXPECT_FALSE(context.checker(Caution::kTight).checkPose(there).collides);
  }
}

TEST(Unstick, DeclinesWhenTouchingNothingOrBlockedBothWays) {
  Unstick unstick(RecoveryParams{});
  {
    SCOPED_TRACE("free");
    const CheckerSetup setup = world({block(2.0)}, {});
    EXPECT_FALSE(unstick.propose(CycleContext(setup, kOrigin, 0.0, kGoal, {})));
  }
  {
    SCOPED_TRACE("blocks touching the front and 0.2 m behind the back");
    const CheckerSetup setup = world({block(1.0), block(-1.2)}, {});
    EXPECT_FALSE(unstick.propose(CycleContext(setup, kOrigin, 0.0, kGoal, {})));
  }
}

namespace {

// An obstacle driving south along x = lane, 2.6 s from the robot's side.
MovingObstacleModel southbound(const double lane) { return obstacle({lane, 3.5}, {0.0, -1.0}); }

// What the straight drive of `manoeuvre` passes and where it ends are safe.
void expectSafeStraightDrive(const CycleContext& context, const Manoeuvre& manoeuvre,
                             const double wait) {
  const double sign = manoeuvre.linear < 0.0 ? -1.0 : 1.0;
  const double arrival = manoeuvre.distance / std::abs(manoeuvre.linear);
  const EdgeMotion motion = EdgeMotion::straight(kOrigin, sign * manoeuvre.distance, 0.0, arrival);
  EXPECT_FALSE(context.checker(Caution::kTight).checkMotion(motion).collides);
  EXPECT_TRUE(safeToWait(context, motion.at(arrival), arrival, wait));
}

}  // namespace

TEST(BackOff, BacksOffWhatComesAtItsNoseAndPullsAwayFromWhatComesAtItsTail) {
  // Lanes through the robot's nose (x = 0.8; its front is at 0.5) and through its tail.
  const RecoveryParams params;
  BackOff back_off(params);
  for (const double lane : {0.8, -0.8}) {
    SCOPED_TRACE("lane x = " + std::to_string(lane));
    const CheckerSetup setup = world({}, {southbound(lane)});
    const CycleContext context(setup, kOrigin, 0.0, kGoal, {});
    ASSERT_FALSE(safeToWait(context, kOrigin, 0.0, params.wait)) << "the case is a real one";
    const std::optional<Manoeuvre> manoeuvre = back_off.propose(context);
    ASSERT_TRUE(manoeuvre);
    EXPECT_EQ(manoeuvre->kind, lane > 0.0 ? Kind::kBackOff : Kind::kPullAway);
    EXPECT_FALSE(manoeuvre->followsPath());
    EXPECT_EQ(manoeuvre->linear, (lane > 0.0 ? -1.0 : 1.0) * params.back_off.speed);
    // The shortest of the distances tried: a third of the longest is clear of the lane.
    EXPECT_DOUBLE_EQ(manoeuvre->distance, params.back_off.distance / params.back_off.steps);
    expectSafeStraightDrive(context, *manoeuvre, params.wait);
  }
}

TEST(BackOff, DeclinesWhenStandingIsSafeTurnedOffOrWalledIn) {
  RecoveryParams params;
  {
    SCOPED_TRACE("standing is safe");
    const CheckerSetup setup = world({}, {southbound(3.0)});
    EXPECT_FALSE(BackOff(params).propose(CycleContext(setup, kOrigin, 0.0, kGoal, {})));
  }
  {
    SCOPED_TRACE("a block 0.05 m behind the robot");
    const CheckerSetup setup = world({block(-1.05)}, {southbound(0.8)});
    EXPECT_FALSE(BackOff(params).propose(CycleContext(setup, kOrigin, 0.0, kGoal, {})));
  }
  {
    SCOPED_TRACE("no steps");
    params.back_off.steps = 0;
    const CheckerSetup setup = world({}, {southbound(0.8)});
    EXPECT_FALSE(BackOff(params).propose(CycleContext(setup, kOrigin, 0.0, kGoal, {})));
  }
}
