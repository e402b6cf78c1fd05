// The simulation core with several robots: each with its own command, odometry and laser, the
// laser seeing the other robots, contacts between robots in both robots' logs, and each robot's
// clearance counting the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

// Two Huskies 5 m apart on the x axis, facing each other, in an empty 20 x 20 m arena.
World facingRobots() {
  return parseWorld(
      "format: 1\n"
      "name: facing\n"
      "arena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robots:\n"
      "  - {name: west, namespace: west, urdf: husky.urdf, start: [-2.5, 0, 0], goal: [8, 8, 0]}\n"
      "  - {name: east, namespace: east, urdf: husky.urdf, start: [2.5, 0, 3.14159265],"
      " goal: [-8, -8, 0]}\n",
      "facing.yaml");
}

// The range of the ray straight ahead of robot `robot`'s laser.
float rangeAhead(Simulation& sim, const std::size_t robot) {
  const std::vector<float> ranges = sim.scan(robot);
  return ranges[ranges.size() / 2];
}

// Keeps commanding robot `robot` (v, w) every 0.1 s for `seconds`; the others get no command.
void drive(Simulation& sim, const std::size_t robot, const double v, const double seconds) {
  const double end = sim.time() + seconds;
  while (sim.time() < end - 1e-9) {
    sim.command(robot, v, 0.0);
    sim.advance(0.1);
  }
}

}  // namespace

TEST(SimulationRobots, EachLaserSeesTheOtherRobot) {
  Simulation sim(facingRobots(), SimParams{});
  ASSERT_EQ(sim.robotCount(), 2u);
  // The wall is 10 m away; the other Husky's front about 5 m less both half lengths.
  const float west = rangeAhead(sim, 0), east = rangeAhead(sim, 1);
  EXPECT_GT(west, 3.5f);
  EXPECT_LT(west, 4.8f);
  EXPECT_NEAR(east, west, 0.05f) << "the same view, mirrored";
}

TEST(SimulationRobots, CommandsDriveOnlyTheirRobot) {
  Simulation sim(facingRobots(), SimParams{});
  drive(sim, 1, 0.5, 2.0);
  EXPECT_NEAR(sim.robotPose(0).x, -2.5, 0.01) << "west stays";
  EXPECT_LT(sim.robotPose(1).x, 2.0) << "east drives west";
  EXPECT_NEAR(sim.odometry(0).pose().x, 0.0, 0.01);
  EXPECT_GT(sim.odometry(1).pose().x, 0.5) << "odometry in east's own odom frame";
}

TEST(SimulationRobots, AContactIsInBothRobotsLogs) {
  Simulation sim(facingRobots(), SimParams{});
  drive(sim, 0, 0.8, 6.0);  // west runs into east
  const std::vector<CollisionEvent> west = sim.takeCollisionEvents(0);
  const std::vector<CollisionEvent> east = sim.takeCollisionEvents(1);
  ASSERT_FALSE(west.empty());
  ASSERT_FALSE(east.empty());
  EXPECT_EQ(west.front().obstacle, "east");
  EXPECT_EQ(east.front().obstacle, "west");
  EXPECT_DOUBLE_EQ(west.front().time, east.front().time);
  EXPECT_DOUBLE_EQ(sim.clearance(0).distance, 0.0);
  EXPECT_EQ(sim.clearance(1).obstacle, "west");
}

TEST(SimulationRobots, ClearanceCountsTheOtherRobots) {
  Simulation sim(facingRobots(), SimParams{});
  const ObstacleClearance west = sim.clearance(0);
  EXPECT_EQ(west.obstacle, "east");
  EXPECT_NEAR(west.distance,
              5.0 - sim.world().robots[0].footprint.max_x - sim.world().robots[1].footprint.max_x,
              1e-6);
}

TEST(SimulationRobots, ResetPutsEveryRobotBack) {
  Simulation sim(facingRobots(), SimParams{});
  drive(sim, 1, 0.5, 1.0);
  sim.reset();
  EXPECT_NEAR(sim.robotPose(1).x, 2.5, 1e-6);
  EXPECT_NEAR(sim.odometry(1).pose().x, 0.0, 1e-12);
  EXPECT_TRUE(sim.takeCollisionEvents(0).empty());
}

TEST(SimulationRobots, UnknownRobotIsAnError) {
  Simulation sim(facingRobots(), SimParams{});
  EXPECT_THROW(sim.command(2, 0.1, 0.0), std::out_of_range);
  EXPECT_THROW(sim.robotPose(2), std::out_of_range);
}
