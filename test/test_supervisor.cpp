// The navigation supervisor in the closed loop with the simulator core: perception, replanning
// (Modified RRT* and Dynamic RRT), recoveries and path following, on the report's world with its
// two moving Huskies and on hand-written ones. The goal is reached without a collision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "../src/experiment/scan_from_sim.h"
#include "rrt_replanner/navigation/supervisor.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/input_resolution.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

// The same glue experiment uses.
LaserScanData scanOf(Simulation& sim) { return experiment::scanFromSimulation(sim); }

// A 20 x 20 arena, the robot at the origin facing east with its goal at (8, 8), and a Husky
// patrolling from `from` to `to` at `speed`.
World withOneHusky(const Point2& from, const Point2& to, const double speed) {
  const auto point = [](const Point2& p) {
    return "[" + std::to_string(p.x) + ", " + std::to_string(p.y) + "]";
  };
  return parseWorld(
      "format: 1\nname: t\narena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [0.0, 0.0, 0.0], goal: [8.0, 8.0, 0.0]}\n"
      "moving_obstacles:\n"
      "  - {name: m, urdf: husky.urdf, path: [" +
          point(from) + ", " + point(to) + "], mode: patrol, speed: " + std::to_string(speed) +
          ", drive: kinematic}\n",
      "t.yaml");
}

}  // namespace

TEST(Supervisor, ReachesTheGoalAmongMovingHuskiesWithoutCollision) {
  const World world = loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/report.yaml");
  for (const auto& [algorithm, seed] : std::vector<std::pair<std::string, unsigned long>>{
           {"modified_rrt_star", 0}, {"modified_rrt_star", 6}, {"drrt", 0}, {"drrt", 6}}) {
    SCOPED_TRACE(algorithm + " seed " + std::to_string(seed));  // 6 met husky_obs_1 at its turn
    Simulation sim(world, SimParams{});
    std::mt19937_64 rng(seed);
    SupervisorParams params;
    params.algorithm = algorithm;
    Supervisor supervisor(world, world.robot().footprint, params, rng);
    supervisor.setGoal(Point2{world.robot().goal.x, world.robot().goal.y});
    long collisions = 0;
    bool reached = false;
    while (sim.time() < 120.0 && !reached) {
      supervisor.onScan(scanOf(sim));  // 20 Hz: the laser's rate and the control rate
      const FollowerCommand command = supervisor.control(sim.robotPose(), sim.time());
      reached = command.reached;
      sim.command(command.linear, command.angular);
      sim.advance(0.05);
      collisions += static_cast<long>(sim.takeCollisionEvents().size());
    }
    EXPECT_TRUE(reached) << "at " << sim.robotPose().x << ", " << sim.robotPose().y;
    EXPECT_EQ(collisions, 0);
    EXPECT_EQ(supervisor.state(), SupervisorState::kReached);
    const SupervisorStats& stats = supervisor.stats();
    EXPECT_GT(stats.replans, 0) << "the Huskies made it replan";
    ASSERT_EQ(stats.replan_outcomes.size(), stats.replan_ms.size());
    const long reused = std::count(stats.replan_outcomes.begin(), stats.replan_outcomes.end(),
                                   ReplanOutcome::kReused);
    if (algorithm == "drrt") {
      EXPECT_GT(reused, 0) << "some repairs reconnect to the tree without a sample";
    } else {
      EXPECT_EQ(reused, 0) << "every Modified RRT* plan starts from scratch";
    }
  }
}

TEST(Supervisor, DoesNotSlowDownInALaneAheadOfAHusky) {
  // Modified RRT* on report.yaml, seed 1, as `experiment episode --latency zero` runs it: the
  // robot crosses husky_obs_1's lane 1.7 m ahead of it. Its path was checked at cruise speed;
  // slowed near the Husky as it came (to 0.6 m/s), it was still in the lane when the Husky got
  // there, found no way out in time and was hit (40 contact events from t = 21.8 s). It slows
  // only where the path is free at the slower speed too, and crosses at full speed.
  const World world = loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/report.yaml");
  SimParams sim_params;
  sim_params.seed = 1;
  Simulation sim(world, sim_params);
  std::mt19937_64 rng(1);
  SupervisorParams params;
  params.algorithm = "modified_rrt_star";
  Supervisor supervisor(world, world.robot().footprint, params, rng);
  supervisor.setGoal(Point2{world.robot().goal.x, world.robot().goal.y});
  long collisions = 0;
  bool reached = false;
  while (sim.time() < 120.0 && !reached) {
    supervisor.onScan(scanOf(sim));
    const FollowerCommand command =
        supervisor.control(atInputResolution(sim.robotPose()), atStampResolution(sim.time()));
    reached = command.reached;
    sim.command(command.linear, command.angular);
    sim.advance(0.05);
    collisions += static_cast<long>(sim.takeCollisionEvents().size());
  }
  EXPECT_TRUE(reached);
  EXPECT_EQ(collisions, 0);
}

TEST(Supervisor, EscapesAnObstacleDrivingAtItWhenNoPlanIsFound) {
  // One iteration per plan never reaches the far goal, so the robot would stand still; a Husky
  // drives straight at it. It must get out of the way. (Head-on at 0.6 m/s the 3 s trigger comes
  // too late for a robot that turns before it drives: a known limit.)
  const World world = withOneHusky(Point2{6.0, 0.0}, Point2{-8.0, 0.0}, 0.3);
  Simulation sim(world, SimParams{});
  std::mt19937_64 rng(1);
  SupervisorParams params;
  params.iterations = 1;
  Supervisor supervisor(world, world.robot().footprint, params, rng);
  supervisor.setGoal(Point2{8.0, 8.0});
  long collisions = 0;
  bool escaped = false;
  while (sim.time() < 30.0) {
    supervisor.onScan(scanOf(sim));
    const FollowerCommand command = supervisor.control(sim.robotPose(), sim.time());
    escaped = escaped || supervisor.stats().last_reason.kind == ReplanReason::Kind::kEscape;
    sim.command(command.linear, command.angular);
    sim.advance(0.05);
    collisions += static_cast<long>(sim.takeCollisionEvents().size());
  }
  EXPECT_TRUE(escaped);
  EXPECT_EQ(collisions, 0) << "the Husky passed where the robot stood";
}

namespace {

// A robot standing at the origin, facing east, that finds no plan (one iteration) and no escape
// (no candidates), while a Husky drives south at 0.6 m/s along x = lane. 20 s of it.
struct Standoff {
  long collisions{0};
  std::vector<std::pair<ReplanReason::Kind, FollowerCommand>> recoveries;  // back off, pull away
  Pose2 end;
};

Standoff standOff(const double lane, const int back_off_steps) {
  const World world = withOneHusky(Point2{lane, 7.0}, Point2{lane, -8.0}, 0.6);
  Simulation sim(world, SimParams{});
  std::mt19937_64 rng(1);
  SupervisorParams params;
  params.iterations = 1;
  params.recovery.escape.candidates = 0;
  params.recovery.back_off.steps = back_off_steps;
  Supervisor supervisor(world, world.robot().footprint, params, rng);
  supervisor.setGoal(Point2{8.0, 8.0});
  Standoff run;
  while (sim.time() < 20.0) {
    supervisor.onScan(scanOf(sim));
    const FollowerCommand command = supervisor.control(sim.robotPose(), sim.time());
    const ReplanReason::Kind reason = supervisor.stats().last_reason.kind;
    if (reason == ReplanReason::Kind::kBackOff || reason == ReplanReason::Kind::kPullAway) {
      run.recoveries.emplace_back(reason, command);
    }
    sim.command(command.linear, command.angular);
    sim.advance(0.05);
    run.collisions += static_cast<long>(sim.takeCollisionEvents().size());
  }
  run.end = sim.robotPose();
  return run;
}

}  // namespace

TEST(Supervisor, BacksOffWhenAnObstacleComesAtItsNose) {
  // The Husky's lane x = 0.8 runs through the robot's nose (its front is at x = 0.5): every turn
  // on the spot sweeps the nose into the lane. Backing off is the way out; without it the Husky
  // hits.
  for (const int steps : {3, 0}) {
    SCOPED_TRACE(steps == 0 ? "no back-off" : "back-off");
    const Standoff run = standOff(0.8, steps);
    EXPECT_EQ(run.recoveries.empty(), steps == 0);
    for (const auto& [reason, command] : run.recoveries) {
      EXPECT_EQ(reason, ReplanReason::Kind::kBackOff);
      EXPECT_LT(command.linear, 0.0);
      EXPECT_EQ(command.angular, 0.0);
    }
    if (steps > 0) {
      EXPECT_EQ(run.collisions, 0) << "the Husky passed in front of the robot";
      EXPECT_LT(run.end.x, -0.3) << "backed off, and not farther than needed";
      EXPECT_GT(run.end.x, -2.0);
    } else {
      EXPECT_GT(run.collisions, 0) << "standing still, the robot is hit: the case is a real one";
    }
  }
}

TEST(Supervisor, PullsAwayWhenAnObstacleComesAtItsTail) {
  // The lane through the robot's tail instead (x = -0.8; its back is at x = -0.5): backing would
  // meet the Husky, driving straight on gets the tail out of its lane.
  const Standoff run = standOff(-0.8, SupervisorParams{}.recovery.back_off.steps);
  EXPECT_FALSE(run.recoveries.empty());
  for (const auto& [reason, command] : run.recoveries) {
    EXPECT_EQ(reason, ReplanReason::Kind::kPullAway);
    EXPECT_GT(command.linear, 0.0);
    EXPECT_EQ(command.angular, 0.0);
  }
  EXPECT_EQ(run.collisions, 0) << "the Husky passed behind the robot";
  EXPECT_GT(run.end.x, 0.3) << "pulled away, and not farther than needed";
  EXPECT_LT(run.end.x, 2.0);
}

TEST(Supervisor, EveryAlgorithmDrivesToTheGoalAndBadGoalsFail) {
  // Informed RRT* ends its paths anywhere in the goal region, often at its rim: the follower must
  // still bring the robot within the goal tolerance (it once stopped short and replanned forever).
  const World world = parseWorld(
      "format: 1\nname: t\narena: {size: [16.0, 16.0], wall_thickness: 0.5, wall_height: 1.0}\n"
      "robot: {urdf: husky.urdf, start: [-5.0, 0.0, 0.0], goal: [5.0, 1.0, 0.0]}\n"
      "blocks:\n  - {name: b, center: [0.0, 0.5], size: [1.0, 3.0], height: 1.0}\n",
      "t.yaml");
  for (const std::string& algorithm : replanningPlannerNames()) {
    SCOPED_TRACE(algorithm);
    Simulation sim(world, SimParams{});
    std::mt19937_64 rng(2);
    SupervisorParams params;
    params.algorithm = algorithm;
    Supervisor supervisor(world, world.robot().footprint, params, rng);
    supervisor.setGoal(Point2{5.0, 1.0});
    bool reached = false;
    while (sim.time() < 40.0 && !reached) {
      supervisor.onScan(scanOf(sim));
      const FollowerCommand command = supervisor.control(sim.robotPose(), sim.time());
      reached = command.reached;
      sim.command(command.linear, command.angular);
      sim.advance(0.05);
    }
    EXPECT_TRUE(reached) << "at " << sim.robotPose().x << ", " << sim.robotPose().y;
    EXPECT_LE(std::hypot(sim.robotPose().x - 5.0, sim.robotPose().y - 1.0), params.goal_tolerance);
    // Between replans the planner was asked to improve its path; only RRTX keeps a graph to.
    EXPECT_FALSE(supervisor.stats().improve_ms.empty());
    if (algorithm != "rrtx") {
      EXPECT_EQ(supervisor.stats().improvements, 0);
    }

    // A goal inside the block: failed, with the reason, and the robot told to stand still.
    supervisor.setGoal(Point2{0.0, 0.5});
    const FollowerCommand stop = supervisor.control(sim.robotPose(), sim.time());
    EXPECT_EQ(supervisor.state(), SupervisorState::kFailed);
    EXPECT_EQ(supervisor.stats().last_reason.kind, ReplanReason::Kind::kPlanFailed);
    EXPECT_EQ(supervisor.stats().last_reason.status, PlannerStatus::kGoalInCollision);
    EXPECT_EQ(stop.linear, 0.0);
    EXPECT_EQ(stop.angular, 0.0);
    // A new, good goal is taken.
    supervisor.setGoal(Point2{-5.0, 0.0});
    supervisor.control(sim.robotPose(), sim.time());
    EXPECT_NE(supervisor.state(), SupervisorState::kFailed);
    // Given up on the way: failed, the reason kept, the robot told to stand still.
    const ReplanReason reason = supervisor.stats().last_reason;
    supervisor.giveUp();
    const FollowerCommand given_up = supervisor.control(sim.robotPose(), sim.time());
    EXPECT_EQ(supervisor.state(), SupervisorState::kFailed);
    EXPECT_EQ(supervisor.stats().last_reason.toString(), reason.toString());
    EXPECT_EQ(given_up.linear, 0.0);
    EXPECT_EQ(given_up.angular, 0.0);
    supervisor.setGoal(Point2{-5.0, 0.0});
    supervisor.control(sim.robotPose(), sim.time());
    // Cleared on the way: idle, the robot told to stand still.
    supervisor.clearGoal();
    const FollowerCommand idle = supervisor.control(sim.robotPose(), sim.time());
    EXPECT_EQ(supervisor.state(), SupervisorState::kIdle);
    EXPECT_FALSE(supervisor.hasGoal());
    EXPECT_TRUE(supervisor.path().empty());
    EXPECT_EQ(idle.linear, 0.0);
    EXPECT_EQ(idle.angular, 0.0);
  }
  SupervisorParams tight;
  tight.goal_tolerance = 0.05;
  std::mt19937_64 rng(1);
  EXPECT_THROW(Supervisor(world, world.robot().footprint, tight, rng), std::invalid_argument);
}
