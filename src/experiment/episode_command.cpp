// experiment episode: the simulator core and the replanner core in one process at sim time, no
// master: sensing at the laser rate, control at 20 Hz, planning between steps with its measured
// wall-clock cost (the robot keeps its last command meanwhile).
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

#include "arguments.h"
#include "commands.h"
#include "json_writer.h"
#include "rrt_replanner/planning/replanner.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/world_loader.h"
#include "statistics.h"

namespace rrt_replanner::experiment {
namespace {

LaserScanData scanOf(Simulation& sim) {
  LaserScanData scan;
  scan.ranges = sim.scan();
  const LaserParams& laser = sim.laser();
  scan.angle_min = laser.angleMin();
  scan.angle_increment = laser.angleIncrement();
  scan.range_min = laser.range_min;
  scan.range_max = laser.range_max;
  const Pose2 base = sim.robotPose();
  const Eigen::Vector3d offset = sim.laserInBase().translation();
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  scan.sensor = Pose2{base.x + c * offset.x() - s * offset.y(),
                      base.y + s * offset.x() + c * offset.y(), base.yaw};
  scan.time = sim.time();
  return scan;
}

}  // namespace

int runEpisode(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"world", "algorithm", "iterations", "seed", "max-sim-time",
                                   "margin", "horizon", "latency"});
  const World world = loadWorld(arguments.text("world"));
  const std::string algorithm =
      arguments.has("algorithm") ? arguments.text("algorithm") : "modified_rrt_star";
  ReplannerParams params;
  if (algorithm == "modified_rrt_star") {
    params.planner = "rrt_star";
  } else if (algorithm == "modified_informed_rrt_star") {
    params.planner = "informed_rrt_star";
  } else {
    throw UsageError("episode: unknown algorithm '" + algorithm +
                     "' (modified_rrt_star, modified_informed_rrt_star)");
  }
  params.iterations = static_cast<long>(arguments.number("iterations", 1000));
  if (params.iterations < 1) throw UsageError("--iterations must be positive");
  params.checker.margin = arguments.number("margin", params.checker.margin);
  params.horizon = arguments.number("horizon", params.horizon);
  const double max_sim_time = arguments.number("max-sim-time", 300.0);
  const auto seed = static_cast<unsigned long>(arguments.number("seed", 0));
  // "measured": the world moves on while the planner thinks, for as long as it thought (the
  // issue's contract; runs then depend on the machine). "zero": planning takes no sim time, and
  // the same seed gives the same episode bit for bit.
  const std::string latency_model =
      arguments.has("latency") ? arguments.text("latency") : "measured";
  if (latency_model != "measured" && latency_model != "zero") {
    throw UsageError("--latency expects 'measured' or 'zero', got '" + latency_model + "'");
  }

  SimParams sim_params;
  sim_params.seed = seed;
  Simulation sim(world, sim_params);
  std::mt19937_64 rng(seed);
  Replanner replanner(world, world.robot.footprint, params, rng);
  replanner.setGoal(Point2{world.robot.goal.x, world.robot.goal.y});

  const double control_period = 0.05, scan_period = 1.0 / sim.laser().rate;
  double next_scan = 0.0;
  long collisions = 0;
  double path_length = 0.0;
  Pose2 last = sim.robotPose();
  const auto wall_begin = std::chrono::steady_clock::now();
  bool reached = false;
  while (sim.time() < max_sim_time && sim.healthy()) {
    if (sim.time() + 1e-9 >= next_scan) {
      replanner.onScan(scanOf(sim));
      next_scan += scan_period;
    }
    const auto begin = std::chrono::steady_clock::now();
    const FollowerCommand command = replanner.control(sim.robotPose(), sim.time());
    const double cost =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (command.reached) {
      reached = true;
      break;
    }
    // Planning took `cost` seconds of wall time: the world went on meanwhile.
    if (latency_model == "measured" && cost > 0.01) sim.advance(std::min(cost, 1.0));
    sim.command(command.linear, command.angular);
    sim.advance(control_period);
    for (const CollisionEvent& event : sim.takeCollisionEvents()) {
      ++collisions;
      std::cerr << "episode: collision with " << event.obstacle << " at t = " << event.time
                << " s, (" << event.position.x << ", " << event.position.y << ")" << std::endl;
    }
    const Pose2 now = sim.robotPose();
    path_length += std::hypot(now.x - last.x, now.y - last.y);
    last = now;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_begin).count();
  const std::vector<double>& plans = replanner.stats().plan_ms;
  const Summary latency = summarize(plans);
  std::cout << JsonObject()
                   .add("reached_goal", reached)
                   .add("collisions", collisions)
                   .add("sim_time_s", sim.time())
                   .add("wall_time_s", wall)
                   .add("path_length", path_length)
                   .add("replans", replanner.stats().replans)
                   .addRaw("replan_ms", JsonObject()
                                            .add("median", latency.median)
                                            .add("p99", quantile(plans, 0.99))
                                            .add("max", latency.max)
                                            .str())
                   .add("algorithm", algorithm)
                   .add("seed", static_cast<long>(seed))
                   .add("last_replan_reason", replanner.stats().last_reason)
                   .str()
            << std::endl;
  return 0;
}

}  // namespace rrt_replanner::experiment
