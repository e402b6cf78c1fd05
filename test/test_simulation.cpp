// The ODE simulation core: skid-steer drive, stale commands, laser ranges, kinematic obstacles,
// collisions, determinism.
#include <gtest/gtest.h>

#include <cmath>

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
