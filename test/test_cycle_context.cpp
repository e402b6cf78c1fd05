// The per-cycle context of the navigation supervisor: one checker per caution and speed, built
// on first use and shared; the predictions read once per cycle. And the reasons' strings, which
// the JSON output and the ROS status carry.
#include <gtest/gtest.h>

#include "rrt_replanner/navigation/cycle_context.h"
#include "rrt_replanner/navigation/status.h"
#include "rrt_replanner/world/constant_velocity_trajectory.h"

using namespace rrt_replanner;

namespace {

// Not copied: its prediction source counts into it.
struct CountingSetup {
  int reads[2]{0, 0};  // predictions asked for, not grown and grown
  CheckerSetup setup;

  CountingSetup() {
    CheckerParams params;
    params.margin = 0.1;
    params.timing.linear_speed = 1.0;
    setup = CheckerSetup{std::make_shared<const StaticScene>(Arena{10.0, 10.0, 0.5, 1.0, {}},
                                                             std::vector<OrientedBox>{}),
                         Footprint::centered(1.0, 0.6), params, [this](const bool grown) {
                           ++reads[grown ? 1 : 0];
                           const double side = grown ? 2.0 : 1.0;
                           return std::vector<MovingObstacleModel>{MovingObstacleModel{
                               "m", Footprint::centered(side, side),
                               std::make_shared<const ConstantVelocityTrajectory>(
                                   Point2{3.0, 0.0}, Point2{0.0, 0.0}, 0.0)}};
                         }};
  }
};

}  // namespace

TEST(CycleContext, BuildsEachCheckerOnceAndSharesIt) {
  CountingSetup counting;
  const CycleContext context(counting.setup, Pose2{0.0, 0.0, 0.0}, 1.0, Point2{4.0, 4.0}, {});
  const MotionChecker& full = context.checker(Caution::kFull);
  EXPECT_EQ(&context.checker(Caution::kFull), &full);
  EXPECT_EQ(context.sharedChecker(Caution::kFull).get(), &full);
  EXPECT_EQ(context.checkersBuilt(), 1u);
  // Each caution and speed is a checker of its own, on the predictions it needs.
  const MotionChecker& no_margin = context.checker(Caution::kNoMargin);
  const MotionChecker& tight = context.checker(Caution::kTight);
  const MotionChecker& slow = context.checker(Caution::kFull, 0.5);
  EXPECT_EQ(context.checkersBuilt(), 4u);
  EXPECT_EQ(full.params().margin, 0.1);
  EXPECT_EQ(no_margin.params().margin, 0.0);
  EXPECT_EQ(tight.params().margin, 0.0);
  EXPECT_EQ(slow.params().timing.linear_speed, 0.5);
  EXPECT_EQ(no_margin.movingObstacles().at(0).footprint.length(), 2.0) << "grown";
  EXPECT_EQ(tight.movingObstacles().at(0).footprint.length(), 1.0) << "the obstacle's own size";
  EXPECT_EQ(counting.reads[0], 1);
  EXPECT_EQ(counting.reads[1], 1);
  context.predictions(true);
  EXPECT_EQ(counting.reads[1], 1);
}

TEST(CycleContext, WantsAScene) {
  const CheckerSetup setup{nullptr, Footprint::centered(1.0, 0.6), CheckerParams{},
                           [](bool) { return std::vector<MovingObstacleModel>{}; }};
  EXPECT_THROW(CycleContext(setup, Pose2{}, 0.0, Point2{}, {}), std::invalid_argument);
}

TEST(ReplanReason, ReadsAsTheStatusAndTheJsonCarryIt) {
  using Kind = ReplanReason::Kind;
  EXPECT_EQ(ReplanReason().toString(), "");
  EXPECT_EQ(ReplanReason(Kind::kPathBlocked, "husky_obs_1", 2.1).toString(),
            "husky_obs_1 at t+2.100000 s");
  EXPECT_EQ(ReplanReason(Kind::kRolloutBlocked, "track_3", 0.4).toString(),
            "driven: track_3 at t+0.400000 s");
  EXPECT_EQ(ReplanReason::planFailed(PlannerStatus::kGoalInCollision).toString(),
            "plan: goal_in_collision");
  EXPECT_EQ(ReplanReason(Kind::kClearAgain).toString(), "clear again");
  EXPECT_EQ(ReplanReason(Kind::kEscape).toString(), "escape");
  EXPECT_EQ(ReplanReason(Kind::kGoOn).toString(), "go on");
  EXPECT_EQ(ReplanReason(Kind::kUnstick).toString(), "unstick");
  EXPECT_EQ(ReplanReason(Kind::kBackOff).toString(), "back off");
  EXPECT_EQ(ReplanReason(Kind::kPullAway).toString(), "pull away");
}
