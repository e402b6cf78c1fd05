// The ODE simulation core: skid-steer drive, stale commands, laser ranges, kinematic obstacles,
// collisions, the ground-truth clearance and its statistics, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "rrt_replanner/sim/clearance_stats.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

World emptyWorld() { return loadWorld(kWorlds + "empty_arena.yaml"); }

// Keeps commanding (v, w) every 0.1 s for `seconds`.
void drive(Simulation& sim, const double v, const double w, const double seconds) {
  const double end = sim.time() + seconds;
  while (sim.time() < end - 1e-9) {
    sim.command(v, w);
    sim.advance(0.1);
  }
}

}  // namespace

TEST(Simulation, DrivesStraightAtTheCommandedSpeed) {
  Simulation sim(emptyWorld(), SimParams{});
  drive(sim, 0.8, 0.0, 2.0);  // accelerate and settle
  const Pose2 a = sim.robotPose();
  const double t0 = sim.time();
  drive(sim, 0.8, 0.0, 3.0);
  const Pose2 b = sim.robotPose();
  const double speed = std::hypot(b.x - a.x, b.y - a.y) / (sim.time() - t0);
  EXPECT_NEAR(speed, 0.8, 0.04) << "within 5 %";
  EXPECT_NEAR(std::abs(shortestRotation(a.yaw, b.yaw)), 0.0, 0.05) << "straight";
  EXPECT_NEAR(b.y, -8.0, 0.2) << "no drift sideways";
}

TEST(Simulation, TurnsInPlaceAtTheCommandedRate) {
  Simulation sim(emptyWorld(), SimParams{});
  drive(sim, 0.0, 1.0, 1.0);
  const Pose2 a = sim.robotPose();
  double turned = 0.0, previous = a.yaw;
  const double t0 = sim.time();
  for (int i = 0; i < 30; ++i) {
    drive(sim, 0.0, 1.0, 0.1);
    turned += shortestRotation(previous, sim.robotPose().yaw);
    previous = sim.robotPose().yaw;
  }
  const double rate = turned / (sim.time() - t0);
  EXPECT_NEAR(rate, 1.0, 0.05) << "within 5 %";
  const Pose2 b = sim.robotPose();
  EXPECT_LT(std::hypot(b.x - a.x, b.y - a.y), 0.15) << "in place";
}

TEST(Simulation, StaleCommandStopsTheRobot) {
  Simulation sim(emptyWorld(), SimParams{});
  drive(sim, 1.0, 0.0, 2.0);
  EXPECT_GT(std::hypot(sim.robotTwist().vx, sim.robotTwist().vy), 0.9);
  sim.advance(1.0);  // no command for 1 s: 0.25 s timeout, then a 3 m/s^2 ramp down
  EXPECT_LT(std::hypot(sim.robotTwist().vx, sim.robotTwist().vy), 0.02);
}

TEST(Simulation, NonFiniteCommandsAreIgnored) {
  Simulation sim(emptyWorld(), SimParams{});
  EXPECT_FALSE(sim.command(NAN, 0.0));
  EXPECT_FALSE(sim.command(0.0, INFINITY));
  sim.advance(0.5);
  EXPECT_TRUE(sim.healthy());
  EXPECT_NEAR(sim.robotPose().x, -8.0, 1e-3);
}

namespace {

// Distance from `o` along angle `a` to the inside of an arena of half sizes hx, hy.
double toWalls(const Point2& o, const double a, const double hx, const double hy) {
  const double c = std::cos(a), s = std::sin(a);
  double t = 1e9;
  if (c > 1e-12) t = std::min(t, (hx - o.x) / c);
  if (c < -1e-12) t = std::min(t, (-hx - o.x) / c);
  if (s > 1e-12) t = std::min(t, (hy - o.y) / s);
  if (s < -1e-12) t = std::min(t, (-hy - o.y) / s);
  return t;
}

}  // namespace

TEST(Simulation, LaserRangesToWallsAndABlock) {
  // The empty 20 x 20 m arena, robot at (-8, -8) facing +x; then a 1 x 1 m block 3 m ahead.
  for (const bool with_block : {false, true}) {
    std::string text =
        "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
        "robot: {urdf: husky.urdf, start: [-8.0, -8.0, 0.0], goal: [8.0, 8.0, 0.0]}\n";
    if (with_block)
      text += "blocks: [{name: b, center: [-4.0, -8.0], size: [1.0, 1.0], height: 1.0}]\n";
    Simulation sim(parseWorld(text, "t.yaml"), SimParams{});
    sim.advance(0.2);  // settle on the wheels
    const std::vector<float> ranges = sim.scan();
    const LaserParams& laser = sim.laser();
    ASSERT_EQ(static_cast<int>(ranges.size()), laser.rays);
    const Eigen::Isometry3d base = Eigen::Translation3d(sim.robotPose().x, sim.robotPose().y, 0) *
                                   Eigen::AngleAxisd(sim.robotPose().yaw, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d o = base * sim.laserInBase().translation();
    for (int i = 0; i < laser.rays; i += 7) {
      const double a = sim.robotPose().yaw + laser.angleMin() + i * laser.angleIncrement();
      double expected = toWalls(Point2{o.x(), o.y()}, a, 10.0, 10.0);
      if (with_block) {  // slab intersection with the block [-4.5, -3.5] x [-8.5, -7.5]
        const double c = std::cos(a), s = std::sin(a);
        double enter = 0.0, leave = 1e9;
        const double lo[2] = {-4.5, -8.5}, hi[2] = {-3.5, -7.5}, p[2] = {o.x(), o.y()};
        const double d[2] = {c, s};
        for (int k = 0; k < 2; ++k) {
          if (std::abs(d[k]) < 1e-12) {
            if (p[k] < lo[k] || p[k] > hi[k]) enter = 1e9;
            continue;
          }
          const double t1 = (lo[k] - p[k]) / d[k], t2 = (hi[k] - p[k]) / d[k];
          enter = std::max(enter, std::min(t1, t2));
          leave = std::min(leave, std::max(t1, t2));
        }
        if (enter <= leave && enter < expected) expected = enter;
      }
      EXPECT_NEAR(ranges[i], expected, 0.01) << "ray " << i;
    }
  }
}

TEST(Simulation, KinematicObstaclesFollowTheirExactPose) {
  const World world = loadWorld(kWorlds + "report.yaml");
  Simulation sim(world, SimParams{});
  for (const double t : {0.5, 3.3, 10.7, 31.1}) {
    sim.advance(t - sim.time());
    const std::vector<ObstacleState> states = sim.obstacles();
    ASSERT_EQ(states.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
      const Pose2 expected = world.moving_obstacles[i].trajectory->pose(sim.time());
      EXPECT_NEAR(states[i].pose.x, expected.x, 1e-6) << states[i].name << " t " << t;
      EXPECT_NEAR(states[i].pose.y, expected.y, 1e-6) << states[i].name << " t " << t;
      EXPECT_NEAR(std::abs(shortestRotation(states[i].pose.yaw, expected.yaw)), 0.0, 1e-9);
    }
  }
}

TEST(Simulation, DrivingIntoABlockIsACollisionEventAndNoNan) {
  Simulation sim(loadWorld(kWorlds + "report_static.yaml"), SimParams{});
  drive(sim, 1.0, 0.0, 8.0);  // from (-12, 12) straight into block_1 (x from -7)
  const std::vector<CollisionEvent> events = sim.takeCollisionEvents();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().obstacle, "block_1");
  EXPECT_NEAR(events.front().position.x, -7.0, 0.05);
  EXPECT_TRUE(sim.healthy());
  EXPECT_LT(sim.robotPose().x, -7.0 - 0.45) << "stopped by the block, not through it";
  drive(sim, -1.0, 2.0, 3.0);  // and away again, spinning
  EXPECT_TRUE(sim.healthy());
  EXPECT_TRUE(std::isfinite(sim.robotPose().x) && std::isfinite(sim.robotTwist().wz));
}

TEST(Simulation, SameSeedSameTrajectoryBitForBit) {
  const World world = loadWorld(kWorlds + "report.yaml");
  std::vector<Pose2> runs[2];
  for (auto& poses : runs) {
    Simulation sim(world, SimParams{});
    for (int i = 0; i < 40; ++i) {
      sim.command(0.8, i % 10 < 5 ? 0.7 : -0.4);
      sim.advance(0.1);
      poses.push_back(sim.robotPose());
    }
  }
  for (size_t i = 0; i < runs[0].size(); ++i) {
    EXPECT_EQ(runs[0][i].x, runs[1][i].x);
    EXPECT_EQ(runs[0][i].y, runs[1][i].y);
    EXPECT_EQ(runs[0][i].yaw, runs[1][i].yaw);
  }
}

TEST(Simulation, UrdfWithoutWheelJointsIsRefused) {
  const std::string urdf = ::testing::TempDir() + "no_wheels.urdf";
  std::ofstream(urdf) << R"(<robot name="r"><link name="base_link"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="1 1 1"/></geometry></collision></link></robot>)";
  const std::string text =
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: " +
      urdf + ", start: [-8.0, -8.0, 0.0], goal: [8.0, 8.0, 0.0]}\n";
  try {
    Simulation sim(parseWorld(text, "t.yaml"), SimParams{});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("front_left_wheel"), std::string::npos) << e.what();
  }
}

TEST(Simulation, WheelDrivenObstacleTracksItsPath) {
  // A patrol driven by the obstacle's own motors (`drive: wheels`): it reverses at the ends.
  const std::string text =
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [-8.0, -8.0, 0.0], goal: [8.0, 8.0, 0.0]}\n"
      "moving_obstacles:\n"
      "  - {name: m, urdf: husky.urdf, path: [[-5.0, 3.0], [5.0, 3.0]], mode: patrol, "
      "speed: 0.5, drive: wheels}\n";
  const World world = parseWorld(text, "t.yaml");
  Simulation sim(world, SimParams{});
  double worst = 0.0;
  for (int i = 0; i < 600; ++i) {  // 60 s: three reversals
    sim.advance(0.1);
    const Pose2 expected = world.moving_obstacles[0].trajectory->pose(sim.time());
    const Pose2 actual = sim.obstacles()[0].pose;
    worst = std::max(worst, std::hypot(actual.x - expected.x, actual.y - expected.y));
  }
  EXPECT_TRUE(sim.healthy());
  EXPECT_LT(worst, 0.3) << "tracking error";
}

TEST(Simulation, ResetPutsEveryVehicleBackAsAtTheStart) {
  const World world = parseWorld(
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [-8.0, -8.0, 0.0], goal: [8.0, 8.0, 0.0]}\n"
      "moving_obstacles:\n"
      "  - {name: w, urdf: husky.urdf, path: [[-5.0, 3.0], [5.0, 3.0]], mode: patrol, speed: 0.5, "
      "drive: wheels}\n"
      "  - {name: k, urdf: husky.urdf, path: [[-5.0, -3.0], [5.0, -3.0]], mode: patrol, "
      "speed: 0.5, drive: kinematic}\n",
      "t.yaml");
  Simulation fresh(world, SimParams{}), reset(world, SimParams{});
  drive(reset, 0.8, 0.5, 5.0);
  reset.reset();
  EXPECT_EQ(reset.time(), 0.0);
  for (size_t i = 0; i < 2; ++i) {
    const Pose2 start = world.moving_obstacles[i].trajectory->pose(0.0);
    EXPECT_NEAR(reset.obstacles()[i].pose.x, start.x, 1e-9) << reset.obstacles()[i].name;
  }
  drive(fresh, 0.5, 0.0, 3.0);
  drive(reset, 0.5, 0.0, 3.0);
  EXPECT_NEAR(reset.robotPose().x, fresh.robotPose().x, 1e-3);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(reset.obstacles()[i].pose.x, fresh.obstacles()[i].pose.x, 1e-3)
        << fresh.obstacles()[i].name;
    EXPECT_NEAR(reset.obstacles()[i].pose.y, fresh.obstacles()[i].pose.y, 1e-3);
  }
}

TEST(Simulation, LaserSeesAnotherHusky) {
  // A kinematic Husky 3.5 m ahead, side on (heading +y): the ray along the robot's x axis passes
  // between its wheels and meets its chassis side, 0.285 m from its centre.
  const std::string text =
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [-8.0, -8.0, 0.0], goal: [8.0, 8.0, 0.0]}\n"
      "moving_obstacles:\n"
      "  - {name: m, urdf: husky.urdf, path: [[-4.0, -8.0], [-4.0, 2.0]], mode: patrol, "
      "speed: 0.001, drive: kinematic}\n";
  Simulation sim(parseWorld(text, "t.yaml"), SimParams{});
  sim.advance(0.1);
  const std::vector<float> ranges = sim.scan();
  const double laser_x = sim.robotPose().x + sim.laserInBase().translation().x();
  const double expected = (-4.0 - 0.5709 / 2) - laser_x;
  EXPECT_NEAR(ranges[359], expected, 0.01);
  EXPECT_NEAR(ranges[360], expected, 0.01);
}

TEST(Simulation, RandomCommandsAndCrashesNeverBlowUp) {
  Simulation sim(loadWorld(kWorlds + "report.yaml"), SimParams{});
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> v(-1.5, 1.5), w(-3.0, 3.0);
  long collisions = 0;
  for (int i = 0; i < 600; ++i) {  // 60 s of random commands at 10 Hz, limits exceeded on purpose
    sim.command(v(rng), w(rng));
    sim.advance(0.1);
    collisions += static_cast<long>(sim.takeCollisionEvents().size());
    ASSERT_TRUE(sim.healthy()) << "at " << sim.time();
    const PlanarTwist t = sim.robotTwist();
    ASSERT_LT(std::hypot(t.vx, t.vy), 2.0) << "runaway at " << sim.time();
    ASSERT_LT(std::abs(t.wz), 6.0) << "runaway spin at " << sim.time();
  }
  // And a variable step keeps it sane too.
  sim.step(0.004);
  sim.step(std::numeric_limits<double>::quiet_NaN());  // ignored
  EXPECT_TRUE(sim.healthy());
  EXPECT_TRUE(std::isfinite(sim.robotPose().x));
}

TEST(Simulation, ZeroMassUrdfIsRefused) {
  const std::string urdf = ::testing::TempDir() + "zero_mass.urdf";
  std::ifstream husky(std::string(RRT_REPLANNER_SOURCE_DIR) + "/urdf/husky.urdf");
  std::string text((std::istreambuf_iterator<char>(husky)), std::istreambuf_iterator<char>());
  const std::string from = "<mass value=\"2.637\"/>";
  text.replace(text.find(from), from.size(), "<mass value=\"0\"/>");  // the front left wheel
  std::ofstream(urdf) << text;
  const std::string world =
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: " +
      urdf + ", start: [-8.0, -8.0, 0.0], goal: [8.0, 8.0, 0.0]}\n";
  try {
    Simulation sim(parseWorld(world, "t.yaml"), SimParams{});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos) << e.what();
  }
}

TEST(Simulation, ClearanceIsToTheNearestWallBlockOrHusky) {
  // The robot at (-8, -8) facing +x, 2 m from the west and south walls' insides, a block 4 m
  // ahead; then a Husky standing still 2 m ahead, facing +y, its left side to the robot.
  const std::string arena =
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [-8.0, -8.0, 0.0], goal: [8.0, 8.0, 0.0]}\n"
      "blocks: [{name: b, center: [-4.0, -8.0], size: [1.0, 1.0], height: 1.0}]\n";
  const std::string husky =
      "moving_obstacles:\n"
      "  - {name: m, urdf: husky.urdf, path: [[-6.0, -8.0], [-6.0, 6.0]], mode: patrol, "
      "speed: 0.0001, drive: kinematic}\n";
  for (const bool with_husky : {false, true}) {
    const World world = parseWorld(arena + (with_husky ? husky : ""), "t.yaml");
    Simulation sim(world, SimParams{});
    sim.advance(0.2);  // settle on the wheels
    const Pose2 robot = sim.robotPose();
    ASSERT_NEAR(robot.yaw, 0.0, 1e-3);
    const Footprint& f = world.robot().footprint;
    const ObstacleClearance c = sim.clearance();
    if (with_husky) {
      const double side = sim.obstacles()[0].pose.x - world.moving_obstacles[0].footprint.max_y;
      EXPECT_EQ(c.obstacle, "m");
      EXPECT_NEAR(c.distance, side - (robot.x + f.max_x), 2e-3);
    } else {
      // The Husky is longer than it is wide: the west wall, behind it, is the nearest.
      EXPECT_EQ(c.obstacle, "wall_west");
      EXPECT_NEAR(c.distance, robot.x + f.min_x + 10.0, 2e-3);
      EXPECT_LT(c.distance, robot.y + f.min_y + 10.0);
      EXPECT_LT(c.distance, -4.5 - (robot.x + f.max_x)) << "the block is further";
    }
  }
}

TEST(Simulation, ClearanceIsZeroAgainstABlock) {
  Simulation sim(loadWorld(kWorlds + "report_static.yaml"), SimParams{});
  EXPECT_GT(sim.clearance().distance, 0.5);
  drive(sim, 1.0, 0.0, 8.0);  // into block_1, as above
  ASSERT_FALSE(sim.takeCollisionEvents().empty());
  EXPECT_EQ(sim.clearance().distance, 0.0);
  EXPECT_EQ(sim.clearance().obstacle, "block_1");
}

TEST(ClearanceStats, SamplesOnTheGridAndCountsTimeNear) {
  ClearanceStats stats(ClearanceStatsParams{0.05, 0.3});
  EXPECT_TRUE(std::isinf(stats.minDistance()));
  // Physics steps of 1 ms; the distance closes from 1.02 m at 1 m/s, then opens again.
  int samples = 0;
  for (int step = 0; step <= 2000; ++step) {
    const double t = step * 0.001;
    if (!stats.due(t)) continue;
    ++samples;
    stats.add(t, ObstacleClearance{std::abs(1.02 - t), t < 1.02 ? "a" : "b"});
    EXPECT_FALSE(stats.due(t)) << "one sample a time";
  }
  EXPECT_EQ(samples, 41);  // 0, 0.05, ..., 2.0
  EXPECT_EQ(stats.samples(), 41);
  EXPECT_NEAR(stats.minDistance(), 0.02, 1e-9) << "the sampled least distance";
  EXPECT_NEAR(stats.minTime(), 1.0, 1e-9);
  EXPECT_EQ(stats.minObstacle(), "a");
  // Closer than 0.3 m from t = 0.72 to 1.32: the samples 0.75 ... 1.30, twelve of 0.05 s.
  EXPECT_NEAR(stats.timeNear(), 0.6, 1e-9);
}

TEST(ClearanceStats, AGapDoesNotBurstAndBadParametersAreRefused) {
  ClearanceStats stats;
  stats.add(0.0, ObstacleClearance{1.0, "a"});
  EXPECT_FALSE(stats.due(0.049));
  EXPECT_TRUE(stats.due(0.05));
  stats.add(0.337, ObstacleClearance{0.2, "b"});  // late: the next one is back on the grid
  EXPECT_FALSE(stats.due(0.349));
  EXPECT_TRUE(stats.due(0.35));
  EXPECT_EQ(stats.minObstacle(), "b");
  EXPECT_NEAR(stats.timeNear(), 0.05, 1e-12);
  EXPECT_THROW(ClearanceStats(ClearanceStatsParams{0.0, 0.3}), std::invalid_argument);
  EXPECT_THROW(ClearanceStats(ClearanceStatsParams{0.05, -1.0}), std::invalid_argument);
}
