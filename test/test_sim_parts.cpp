// The simulation's parts on their own: the collision log's events, the laser against ODE geoms
// (what it sees, what it leaves out), and the obstacle drivers on a Husky in a bare ODE world.
#include <gtest/gtest.h>

#include <cmath>

#include "rrt_replanner/sim/contact_model.h"
#include "rrt_replanner/sim/geom_tag.h"
#include "rrt_replanner/sim/laser.h"
#include "rrt_replanner/sim/obstacle_driver.h"
#include "rrt_replanner/sim/ode_handles.h"
#include "rrt_replanner/world/constant_velocity_trajectory.h"
#include "rrt_replanner/world/urdf_robot.h"

using namespace rrt_replanner;

TEST(CollisionLog, AnEventWhenATouchStartsNotWhileItLasts) {
  CollisionLog log;
  log.touch("block", Point2{1.0, 2.0});
  log.touch("block", Point2{5.0, 5.0});  // a second contact point of the same step
  log.endStep(0.001);
  for (int i = 2; i <= 5; ++i) {
    log.touch("block", Point2{1.0, 2.0});
    log.endStep(0.001 * i);
  }
  std::vector<CollisionEvent> events = log.takeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].obstacle, "block");
  EXPECT_EQ(events[0].time, 0.001);
  EXPECT_EQ(events[0].position.x, 1.0) << "the first contact point";
  EXPECT_TRUE(log.takeEvents().empty()) << "taken";

  log.endStep(0.006);  // apart for a step, then touching again: a new collision
  log.touch("block", Point2{});
  log.touch("wall", Point2{});
  log.endStep(0.007);
  EXPECT_EQ(log.takeEvents().size(), 2u);

  log.touch("wall", Point2{});
  log.reset();  // what was touched is forgotten with the rest
  log.touch("wall", Point2{});
  log.endStep(0.0);
  EXPECT_EQ(log.takeEvents().size(), 1u);
}

namespace {

// An ODE world with a 1 m box standing at (x, 0), tagged as `owner`'s.
struct BoxWorld {
  OdeLibrary library;
  OdeSpace space{dSimpleSpaceCreate(nullptr)};
  GeomTags tags;

  void addBox(const double x, const int owner) {
    dGeomID box = dCreateBox(space.get(), 1.0, 1.0, 1.0);
    dGeomSetPosition(box, x, 0.0, 0.5);
    setTag(box, tags.add(GeomTag{owner, "box", false, false}));
  }
};

Eigen::Isometry3d laserAt(const double x, const double yaw) {
  return Eigen::Translation3d(x, 0.0, 0.3) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

}  // namespace

TEST(Laser, RangesToABoxAndNothingElse) {
  BoxWorld world;
  world.addBox(4.0, kStaticWorld);  // its near face at x = 3.5
  LaserParams params;
  params.rays = 181;
  params.fov = M_PI;
  Laser laser(params, {world.space.get()}, kRobot);
  const std::vector<float>& ranges = laser.scan(laserAt(0.0, 0.0));
  ASSERT_EQ(ranges.size(), 181u);
  EXPECT_NEAR(ranges[90], 3.5, 1e-5) << "straight ahead";
  EXPECT_NEAR(ranges[88], 3.5 / std::cos(2.0 * M_PI / 180.0), 1e-4) << "two degrees off";
  EXPECT_EQ(ranges[0], params.noReturn()) << "to the right: nothing";
  EXPECT_EQ(laser.scan(laserAt(0.0, M_PI))[90], params.noReturn()) << "turned away";
}

TEST(Laser, LeavesItsMountOutAndReturnsNothingBelowRangeMin) {
  BoxWorld world;
  world.addBox(0.0, kRobot);  // the vehicle carrying the laser, around it
  world.addBox(3.0, 1);       // another vehicle
  LaserParams params;
  params.rays = 3;
  params.fov = 0.2;
  Laser laser(params, {world.space.get()}, kRobot);
  EXPECT_NEAR(laser.scan(laserAt(0.0, 0.0))[1], 2.5, 1e-5) << "through its own body";
  params.range_min = 2.6;
  Laser blind(params, {world.space.get()}, kRobot);
  EXPECT_EQ(blind.scan(laserAt(0.0, 0.0))[1], params.noReturn()) << "too close to measure";
  params.rays = 0;
  EXPECT_THROW(Laser(params, {world.space.get()}, kRobot), std::invalid_argument);
}

namespace {

// A Husky on a floor in a world of its own, with the simulation's contact model.
struct HuskyWorld {
  OdeLibrary library;
  OdeWorld world{dWorldCreate()};
  OdeSpace ground{dSimpleSpaceCreate(nullptr)};
  OdeSpace fixed{dSimpleSpaceCreate(nullptr)};
  OdeSpace dynamic{dSimpleSpaceCreate(nullptr)};
  GeomTags tags;
  ContactModel contacts{world.get(), 1.0, 1};
  Vehicle husky;

  HuskyWorld(const Pose2& start, const bool kinematic)
      : husky(world.get(), dynamic.get(),
              vehicleModelFromUrdf(
                  loadUrdfRobot(std::string(RRT_REPLANNER_SOURCE_DIR) + "/urdf/husky.urdf")),
              start, kinematic, tags.add(GeomTag{1, "m", false, false}),
              tags.add(GeomTag{1, "m", false, true})) {
    dWorldSetGravity(world.get(), 0, 0, -9.81);
    setTag(dCreatePlane(ground.get(), 0, 0, 1, 0), tags.add(GeomTag{kStaticWorld, "", true}));
  }

  // `seconds` of 1 ms steps, the driver driving.
  void run(ObstacleDriver& driver, const double seconds) {
    for (int i = 0; i < std::lround(seconds / 0.001); ++i) {
      driver.drive(i * 0.001, 0.001);
      contacts.collide(dynamic.get(), ground.get(), fixed.get());
      dWorldQuickStep(world.get(), 0.001);
      contacts.endStep((i + 1) * 0.001);
    }
  }
};

}  // namespace

TEST(ObstacleDriver, KinematicIsExactlyAtPoseOfTWithItsVelocity) {
  const ConstantVelocityTrajectory path(Point2{1.0, 2.0}, Point2{0.3, -0.4}, 0.0);
  HuskyWorld world(path.pose(0.0), true);
  KinematicDriver driver(world.husky, path);
  driver.drive(2.0, 0.001);
  EXPECT_NEAR(world.husky.pose().x, path.pose(2.0).x, 1e-9);
  EXPECT_NEAR(world.husky.pose().y, path.pose(2.0).y, 1e-9);
  EXPECT_NEAR(world.husky.pose().yaw, path.pose(2.0).yaw, 1e-9);
  EXPECT_NEAR(world.husky.twist().vx, 0.3, 1e-6);
  EXPECT_NEAR(world.husky.twist().vy, -0.4, 1e-6);
}

TEST(ObstacleDriver, WheelsCloseACrossTrackErrorThroughTheCrossGain) {
  // pose(t) runs along y = 0 at 0.5 m/s; the Husky starts 0.5 m to its left.
  const ConstantVelocityTrajectory path(Point2{0.0, 0.0}, Point2{0.5, 0.0}, 0.0);
  for (const double cross : {TrackingGains{}.cross, 0.0}) {
    HuskyWorld world(Pose2{0.0, 0.5, 0.0}, false);
    TrackingGains gains;
    gains.cross = cross;
    WheelDriver driver(world.husky, path, DriveLimits{}, 40.0, gains);
    world.run(driver, 8.0);
    const Pose2 at = world.husky.pose();
    if (cross > 0.0) {
      EXPECT_LT(std::abs(at.y), 0.05) << "on the path";
      EXPECT_NEAR(at.x, path.pose(8.0).x, 0.3) << "and keeping up";
    } else {
      EXPECT_GT(at.y, 0.4) << "without the cross-track gain it drives on beside the path";
    }
  }
}
