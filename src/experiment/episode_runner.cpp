// One closed-loop episode (episode_runner.h): sensing at the laser rate, control at 20 Hz,
// planning between steps with its measured wall-clock cost (the robot keeps its last command),
// the ground-truth clearance sampled on its own grid of sim time (clearance_stats.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

#include "arguments.h"
#include "commands.h"
#include "episode_runner.h"
#include "json_writer.h"
#include "rrt_replanner/navigation/supervisor.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/input_resolution.h"
#include "rrt_replanner/world/world_loader.h"
#include "scan_from_sim.h"
#include "statistics.h"

namespace rrt_replanner::experiment {

void setAlgorithm(EpisodeSettings& settings, const std::string& algorithm) {
  const std::vector<std::string> names = replanningPlannerNames();
  if (std::find(names.begin(), names.end(), algorithm) == names.end()) {
    std::string known;
    for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
    throw UsageError("unknown episode algorithm '" + algorithm + "' (" + known + ")");
  }
  settings.supervisor.algorithm = algorithm;
}

namespace {

// The collisions of the last steps, each on stderr if `log`.
void countCollisions(Simulation& sim, const bool log, EpisodeResult& result) {
  for (const CollisionEvent& event : sim.takeCollisionEvents()) {
    ++result.collisions;
    if (log) {
      std::cerr << "episode: collision with " << event.obstacle << " at t = " << event.time
                << " s, (" << event.position.x << ", " << event.position.y << ")" << std::endl;
    }
  }
}

// What the supervisor's searches came to.
void takeStats(const SupervisorStats& stats, EpisodeResult& result) {
  result.replans = stats.replans;
  result.first_plan_ms = stats.first_plan_ms;
  result.replan_ms = stats.replan_ms;
  result.replan_outcomes = stats.replan_outcomes;
  result.last_reason = stats.last_reason;
}

}  // namespace

EpisodeResult runEpisodeOnce(const World& world, const EpisodeSettings& settings) {
  SimParams sim_params;
  sim_params.seed = settings.seed;
  Simulation sim(world, sim_params);
  std::mt19937_64 rng(settings.seed);
  Supervisor supervisor(world, world.robot().footprint, settings.supervisor, rng);
  supervisor.setGoal(Point2{world.robot().goal.x, world.robot().goal.y});

  const double control_period = 0.05, scan_period = 1.0 / sim.laser().rate;
  double next_scan = 0.0;
  EpisodeResult result;
  Pose2 last = sim.robotPose();
  // Whole physics steps, with a clearance sample before each that is due (as sim_node publishes
  // one before its step), so that planning latency does not move the samples.
  const auto advance = [&sim, &result](const double seconds) {
    const long steps = std::lround(seconds / sim.stepSize());
    for (long i = 0; i < steps && sim.healthy(); ++i) {
      result.clearance.sample(sim);
      sim.step();
    }
  };
  const auto wall_begin = std::chrono::steady_clock::now();
  while (sim.time() < settings.max_sim_time && sim.healthy()) {
    if (sim.time() + 1e-9 >= next_scan) {
      supervisor.onScan(scanFromSimulation(sim));
      next_scan += scan_period;
    }
    const auto begin = std::chrono::steady_clock::now();
    const FollowerCommand command =
        supervisor.control(atInputResolution(sim.robotPose()), atStampResolution(sim.time()));
    const double cost =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (command.reached) {
      result.reached_goal = true;
      break;
    }
    // Planning took `cost` seconds of wall time: the world went on meanwhile.
    if (settings.measured_latency && cost > 0.01) advance(std::min(cost, 1.0));
    sim.command(command.linear, command.angular);
    advance(control_period);
    countCollisions(sim, settings.log_collisions, result);
    const Pose2 now = sim.robotPose();
    result.path_length += planarDistance(last, now);
    last = now;
  }
  result.clearance.sample(sim);  // the last moment, when due
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_begin).count();
  result.sim_time = sim.time();
  takeStats(supervisor.stats(), result);
  return result;
}

}  // namespace rrt_replanner::experiment
