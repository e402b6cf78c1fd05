// Perception against ground truth in the simulator: the tracker finds the moving Husky, with its
// position and velocity, and nothing in a static world.
#include <gtest/gtest.h>

#include <cmath>

#include "../src/experiment/scan_from_sim.h"
#include "rrt_replanner/perception/obstacle_tracker.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

// The same glue experiment uses.
LaserScanData scanOf(Simulation& sim) { return experiment::scanFromSimulation(sim); }

}  // namespace

TEST(ObstacleTracker, TracksACrossingHuskyAgainstGroundTruth) {
  const std::string text =
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [-6.0, 0.0, 0.0], goal: [8.0, 8.0, 0.0]}\n"
      "blocks: [{name: b, center: [3.0, 6.0], size: [1.0, 1.0], height: 1.0}]\n"
      "moving_obstacles:\n"
      "  - {name: m, urdf: husky.urdf, path: [[0.0, -6.0], [0.0, 6.0]], mode: patrol, "
      "speed: 0.5, drive: kinematic}\n";
  const World world = parseWorld(text, "t.yaml");
  Simulation sim(world, SimParams{});
  ObstacleTracker tracker(world, TrackerParams{});
  for (int i = 0; i < 100; ++i) {  // 5 s at the laser's 20 Hz
    sim.advance(0.05);
    tracker.update(scanOf(sim));
  }
  ASSERT_EQ(tracker.tracks().size(), 1u) << "one Husky, and the block is static";
  const TrackedObstacle& track = tracker.tracks()[0];
  const ObstacleState truth = sim.obstacles()[0];
  EXPECT_NEAR(track.position.x, truth.pose.x, 0.3);
  EXPECT_NEAR(track.position.y, truth.pose.y, 0.3);
  EXPECT_NEAR(track.velocity.x, 0.0, 0.15);
  EXPECT_NEAR(track.velocity.y, 0.5, 0.15);
  EXPECT_GT(track.hits, 50);
  // Its prediction one second ahead is where the Husky then is.
  const std::vector<MovingObstacleModel> models = tracker.predictions();
  ASSERT_EQ(models.size(), 1u);
  const Pose2 predicted = models[0].trajectory->pose(sim.time() + 1.0);
  sim.advance(1.0);
  const Pose2 later = sim.obstacles()[0].pose;
  EXPECT_NEAR(predicted.x, later.x, 0.4);
  EXPECT_NEAR(predicted.y, later.y, 0.4);
  EXPECT_GE(models[0].footprint.length(), 1.0) << "covers the Husky whatever its heading";
}

TEST(ObstacleTracker, StaticWorldGivesNoTracks) {
  const World world =
      loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/report_static.yaml");
  Simulation sim(world, SimParams{});
  ObstacleTracker tracker(world, TrackerParams{});
  for (int i = 0; i < 40; ++i) {
    sim.command(0.0, 0.8);  // turning on the spot: the laser sweeps walls and blocks
    sim.advance(0.05);
    tracker.update(scanOf(sim));
  }
  EXPECT_TRUE(tracker.tracks().empty()) << tracker.tracks().size() << " phantom tracks";
  EXPECT_TRUE(tracker.dynamicPoints().empty());
}

TEST(ObstacleTracker, AHuskyLeavingTheFieldOfViewKeepsItsVelocity) {
  // A Husky drives south past the robot's left side while the robot turns right on the spot: it
  // slides out of the laser's 270 degrees behind the robot. The part still in view moves along it
  // as the robot turns; the track must not take that for the Husky's velocity, nor take where it
  // entered the field of view for where it was.
  const std::string text =
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [0.0, 0.0, 0.0], goal: [8.0, 8.0, 0.0]}\n"
      "moving_obstacles:\n"
      "  - {name: m, urdf: husky.urdf, path: [[-1.5, 4.0], [-1.5, -8.0]], mode: patrol, "
      "speed: 0.4, drive: kinematic}\n";
  const World world = parseWorld(text, "t.yaml");
  Simulation sim(world, SimParams{});
  ObstacleTracker tracker(world, TrackerParams{});
  double worst = 0.0;
  for (int i = 0; i < 80; ++i) {  // 4 s
    sim.command(0.0, -0.6);
    sim.advance(0.05);
    tracker.update(scanOf(sim));
    const ObstacleState truth = sim.obstacles()[0];
    for (const TrackedObstacle& track : tracker.tracks()) {
      // A track that claims to know its velocity (within about 0.2 m/s) must know it.
      if (std::max(track.covariance(2, 2), track.covariance(3, 3)) > 0.05) continue;
      worst = std::max(
          worst, std::hypot(track.velocity.x - truth.twist.vx, track.velocity.y - truth.twist.vy));
    }
  }
  EXPECT_LT(worst, 0.3) << "m/s of velocity error";
}
