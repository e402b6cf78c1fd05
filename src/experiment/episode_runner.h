// One closed-loop episode: the simulator core and the navigation supervisors, one per robot (as
// each robot runs its own planner_node), in one process at sim time (what `experiment episode`
// prints and `experiment table2` sums up).
#pragma once

#include <string>
#include <vector>

#include "rrt_replanner/navigation/supervisor.h"
#include "rrt_replanner/sim/clearance_stats.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner::experiment {

struct EpisodeSettings {
  SupervisorParams supervisor;  // supervisor.algorithm: replanningPlannerNames()
  unsigned long seed{0};
  double max_sim_time{300.0};
  bool measured_latency{true};  // the world moves on while the planner thinks
  bool log_collisions{true};    // one stderr line per collision event
};

// One robot's episode. Its figures cover the whole episode, which ends when every robot has
// reached its goal (or at max_sim_time); sim_time is when this one reached its goal.
struct EpisodeResult {
  std::string robot;  // World::robots' name
  bool reached_goal{false};
  long collisions{0};
  double sim_time{0.0};
  double wall_time{0.0};
  double path_length{0.0};
  long replans{0};
  double first_plan_ms{0.0};
  std::vector<double> replan_ms;
  std::vector<ReplanOutcome> replan_outcomes;  // of each replan, in the same order
  std::vector<double> improve_ms;              // SupervisorStats::improve_ms
  long improvements{0};
  ReplanReason last_reason;
  ClearanceStats clearance;  // the safety margin over the episode
};

// The algorithms an episode knows; throws UsageError for others.
void setAlgorithm(EpisodeSettings& settings, const std::string& algorithm);

// One result per robot, in World::robots' order. Robots sense each other only through their
// lasers. Under measured latency the world goes on for the longest of the robots' planning times
// of a control cycle, as their planners think side by side.
std::vector<EpisodeResult> runEpisodeOnce(const World& world, const EpisodeSettings& settings);

}  // namespace rrt_replanner::experiment
