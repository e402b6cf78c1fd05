// One closed-loop episode (episode_runner.h): sensing at the laser rate, control at 20 Hz,
// planning between steps with its measured wall-clock cost (the robots keep their last commands),
// the ground-truth clearance sampled on its own grid of sim time (clearance_stats.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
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

// The collisions of robot `robot` in the last steps, each on stderr if `log`.
void countCollisions(Simulation& sim, const std::size_t robot, const bool log,
                     EpisodeResult& result) {
  for (const CollisionEvent& event : sim.takeCollisionEvents(robot)) {
    ++result.collisions;
    if (log) {
      const std::string who = sim.robotCount() > 1 ? result.robot + ": " : "";
      std::cerr << "episode: " << who << "collision with " << event.obstacle
                << " at t = " << event.time << " s, (" << event.position.x << ", "
                << event.position.y << ")" << std::endl;
    }
  }
}

// What the supervisor's searches came to.
void takeStats(const SupervisorStats& stats, EpisodeResult& result) {
  result.replans = stats.replans;
  result.first_plan_ms = stats.first_plan_ms;
  result.replan_ms = stats.replan_ms;
  result.replan_outcomes = stats.replan_outcomes;
  result.improve_ms = stats.improve_ms;
  result.improvements = stats.improvements;
  result.last_reason = stats.last_reason;
}

// One robot of the episode: its own supervisor and random numbers, as its planner_node has.
struct RobotRun {
  RobotRun(const World& world, const std::size_t robot, const EpisodeSettings& settings,
           const Pose2& start)
      : rng(robotSeed(settings.seed, robot)),
        supervisor(world, world.robots[robot].footprint, settings.supervisor, rng),
        last(start) {
    const Pose2& goal = world.robots[robot].goal;
    supervisor.setGoal(Point2{goal.x, goal.y});
    result.robot = world.robots[robot].name;
  }
  // The supervisor holds the generator.
  RobotRun(const RobotRun&) = delete;
  RobotRun& operator=(const RobotRun&) = delete;

  std::mt19937_64 rng;
  Supervisor supervisor;
  EpisodeResult result;
  Pose2 last;  // where the robot was at the last control cycle
};

// Every robot's command for the moment `sim` is at (each first given a scan when `scan_due`),
// and the longest wall time one of them took.
std::vector<FollowerCommand> controlAll(Simulation& sim,
                                        const std::vector<std::unique_ptr<RobotRun>>& runs,
                                        const bool scan_due, double& cost) {
  std::vector<FollowerCommand> commands;
  cost = 0.0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    RobotRun& run = *runs[i];
    if (scan_due) run.supervisor.onScan(scanFromSimulation(sim, i));
    const auto begin = std::chrono::steady_clock::now();
    commands.push_back(
        run.supervisor.control(atInputResolution(sim.robotPose(i)), atStampResolution(sim.time())));
    cost = std::max(
        cost, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
    if (commands.back().reached && !run.result.reached_goal) {
      run.result.reached_goal = true;
      run.result.sim_time = sim.time();
    }
  }
  return commands;
}

bool allReached(const std::vector<std::unique_ptr<RobotRun>>& runs) {
  return std::all_of(runs.begin(), runs.end(),
                     [](const auto& run) { return run->result.reached_goal; });
}

}  // namespace

std::vector<EpisodeResult> runEpisodeOnce(const World& world, const EpisodeSettings& settings) {
  SimParams sim_params;
  sim_params.seed = settings.seed;
  Simulation sim(world, sim_params);
  std::vector<std::unique_ptr<RobotRun>> runs;
  for (std::size_t i = 0; i < sim.robotCount(); ++i) {
    runs.push_back(std::make_unique<RobotRun>(world, i, settings, sim.robotPose(i)));
  }

  const double control_period = 0.05, scan_period = 1.0 / sim.laser().rate;
  double next_scan = 0.0;
  // Whole physics steps, with a clearance sample before each that is due (as sim_node publishes
  // one before its step), so that planning latency does not move the samples.
  const auto sample = [&sim, &runs] {
    for (std::size_t i = 0; i < runs.size(); ++i) runs[i]->result.clearance.sample(sim, i);
  };
  const auto advance = [&sim, &sample](const double seconds) {
    const long steps = std::lround(seconds / sim.stepSize());
    for (long i = 0; i < steps && sim.healthy(); ++i) {
      sample();
      sim.step();
    }
  };
  const auto wall_begin = std::chrono::steady_clock::now();
  while (sim.time() < settings.max_sim_time && sim.healthy()) {
    const bool scan_due = sim.time() + 1e-9 >= next_scan;
    if (scan_due) next_scan += scan_period;
    double cost = 0.0;
    const std::vector<FollowerCommand> commands = controlAll(sim, runs, scan_due, cost);
    if (allReached(runs)) break;
    // Planning took `cost` seconds of wall time: the world went on meanwhile.
    if (settings.measured_latency && cost > 0.01) advance(std::min(cost, 1.0));
    for (std::size_t i = 0; i < runs.size(); ++i) {
      sim.command(i, commands[i].linear, commands[i].angular);
    }
    advance(control_period);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      EpisodeResult& result = runs[i]->result;
      countCollisions(sim, i, settings.log_collisions, result);
      const Pose2 now = sim.robotPose(i);
      result.path_length += planarDistance(runs[i]->last, now);
      runs[i]->last = now;
    }
  }
  sample();  // the last moment, when due
  const double wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_begin).count();
  std::vector<EpisodeResult> results;
  for (const auto& run : runs) {
    EpisodeResult result = run->result;
    result.wall_time = wall_time;
    if (!result.reached_goal) result.sim_time = sim.time();
    takeStats(run->supervisor.stats(), result);
    results.push_back(std::move(result));
  }
  return results;
}

}  // namespace rrt_replanner::experiment
