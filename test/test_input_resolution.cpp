#include <gtest/gtest.h>

#include <cmath>

#include "rrt_replanner/world/input_resolution.h"

namespace rrt_replanner {
namespace {

// A pose and the same pose after a round trip through a rotation (what tf's compositions do to
// it) differ in their last bits; at the input resolution they are one.
TEST(InputResolution, LastBitsOfAPoseVanish) {
  const Pose2 pose{-11.956468567866523, 12.005207198186437, 0.082210221572054};
  const Rotation2 rotation(0.7);
  const Point2 back = rotation.unrotate(rotation.rotate(Point2{pose.x, pose.y}));
  const Pose2 round_trip{back.x, back.y, (pose.yaw + 0.7) - 0.7};
  ASSERT_TRUE(round_trip.x != pose.x || round_trip.y != pose.y || round_trip.yaw != pose.yaw);
  const Pose2 a = atInputResolution(pose), b = atInputResolution(round_trip);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.yaw, b.yaw);
  EXPECT_NEAR(a.x, pose.x, kPoseResolution);
}

TEST(InputResolution, PlusAndMinusPiAreOneHeading) {
  const double pi_up = std::nextafter(M_PI, 4.0), pi_down = std::nextafter(-M_PI, -4.0);
  EXPECT_EQ(atInputResolution(Pose2{0, 0, M_PI}).yaw, atInputResolution(Pose2{0, 0, -M_PI}).yaw);
  EXPECT_EQ(atInputResolution(Pose2{0, 0, pi_up}).yaw, atInputResolution(Pose2{0, 0, pi_down}).yaw);
  EXPECT_LT(atInputResolution(Pose2{0, 0, M_PI}).yaw, 0.0);
}

// What ros::Duration(seconds).toSec() gives: whole nanoseconds, then sec + 1e-9 nsec.
TEST(InputResolution, StampsAsRosTimeHoldsThem) {
  double accumulated = 0.0;
  for (int i = 0; i < 150; ++i) accumulated += 0.001;  // a simulator's clock after 150 steps
  EXPECT_NE(accumulated, 0.15);
  EXPECT_EQ(atStampResolution(accumulated), 1e-9 * 150000000.0);
  EXPECT_EQ(atStampResolution(12.25), 12.0 + 1e-9 * 250000000.0);
  EXPECT_EQ(atStampResolution(-0.25), -1.0 + 1e-9 * 750000000.0);
  EXPECT_EQ(atStampResolution(0.0), 0.0);
}

}  // namespace
}  // namespace rrt_replanner
