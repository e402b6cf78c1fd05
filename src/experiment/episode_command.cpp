// experiment episode and table2: closed-loop episodes (episode_runner.h) and the report's Table 2
// (time to reach the goal at 1000, 2500 and 5000 iterations per plan) over seeds, with the
// safety margins' distribution over the episodes (each episode's least clearance and its time
// within 0.3 m of an obstacle). `episode` prints one JSON line per robot (with its "robot" and
// "namespace" first in a world of several); table2 counts each robot's episode as one.
#include <iostream>

#include "arguments.h"
#include "commands.h"
#include "episode_runner.h"
#include "json_writer.h"
#include "rrt_replanner/world/world_loader.h"
#include "statistics.h"
#include "statistics_json.h"
#include "sweep.h"

namespace rrt_replanner::experiment {
namespace {

// The options and flags both verbs share (readCommon), added to a verb's own.
const std::set<std::string> kCommonFlags{"no-shortcut", "no-back-off", "pursuit-only"};
std::set<std::string> withCommon(std::set<std::string> options) {
  options.insert({"max-sim-time", "margin", "horizon", "latency", "max-linear", "accel-noise",
                  "manoeuvre-time", "reversal-time", "slow-distance"});
  return options;
}

// {"reused": {"replans": n, "ms_median": m}, "searched": ..., "failed": ...}: what the replans
// came to and what each kind cost (a median of all replans hides that they differ tenfold).
std::string byOutcome(const std::vector<double>& ms, const std::vector<ReplanOutcome>& outcomes) {
  JsonObject all;
  for (const ReplanOutcome outcome :
       {ReplanOutcome::kReused, ReplanOutcome::kSearched, ReplanOutcome::kFailed}) {
    std::vector<double> of;
    for (size_t i = 0; i < ms.size() && i < outcomes.size(); ++i) {
      if (outcomes[i] == outcome) of.push_back(ms[i]);
    }
    all.addRaw(toString(outcome), JsonObject()
                                      .add("replans", static_cast<long>(of.size()))
                                      .add("ms_median", quantile(of, 0.5))
                                      .str());
  }
  return all.str();
}

// Options both verbs share into settings.
void readCommon(const Arguments& arguments, EpisodeSettings& settings) {
  settings.supervisor.checker.margin =
      arguments.number("margin", settings.supervisor.checker.margin);
  settings.supervisor.horizon = arguments.number("horizon", settings.supervisor.horizon);
  settings.max_sim_time = arguments.number("max-sim-time", settings.max_sim_time);
  // The knobs the trials of doc/benchmarks.md turn (defaults are the core's).
  SupervisorParams& r = settings.supervisor;
  r.follower.max_linear = arguments.number("max-linear", r.follower.max_linear);
  r.tracker.accel_noise = arguments.number("accel-noise", r.tracker.accel_noise);
  r.tracker.manoeuvre_time = arguments.number("manoeuvre-time", r.tracker.manoeuvre_time);
  r.tracker.reversal_time = arguments.number("reversal-time", r.tracker.reversal_time);
  r.slowing.distance = arguments.number("slow-distance", r.slowing.distance);
  // What each safety piece buys, measured by turning it off (doc/benchmarks.md).
  if (arguments.flag("no-shortcut")) r.shortcut = false;
  if (arguments.flag("no-back-off")) r.recovery.back_off.steps = 0;
  if (arguments.flag("pursuit-only")) r.rollout.time = 0.0;
  if (!(r.follower.max_linear > 0.0)) throw UsageError("--max-linear must be positive");
  if (!(r.slowing.distance > r.slowing.closest)) {
    throw UsageError("--slow-distance must be more than " + std::to_string(r.slowing.closest) +
                     " m");
  }
  if (!(r.tracker.accel_noise > 0.0)) throw UsageError("--accel-noise must be positive");
  if (!(r.tracker.manoeuvre_time >= 0.0) || !(r.tracker.reversal_time >= 0.0)) {
    throw UsageError("--manoeuvre-time and --reversal-time must be >= 0");
  }
  // "measured": the world moves on while the planner thinks, for as long as it thought, as it
  // does for a real robot (runs then depend on the machine). "zero": planning takes no sim time,
  // and the same seed gives the same episode bit for bit.
  const std::string latency = arguments.has("latency") ? arguments.text("latency") : "measured";
  if (latency != "measured" && latency != "zero") {
    throw UsageError("--latency expects 'measured' or 'zero', got '" + latency + "'");
  }
  settings.measured_latency = latency == "measured";
}

// What the episodes of one (algorithm, budget) came to over the seeds.
struct EpisodeSamples {
  std::vector<double> times, path_lengths;  // of the episodes that reached the goal
  std::vector<double> replan_ms, clearances, times_near, improve_ms;
  std::vector<ReplanOutcome> outcomes;
  long reached{0}, collisions{0}, with_collisions{0};

  void add(const EpisodeResult& r) {
    reached += r.reached_goal;
    collisions += r.collisions;
    with_collisions += r.collisions > 0;
    if (r.reached_goal) {
      times.push_back(r.sim_time);
      path_lengths.push_back(r.path_length);
    }
    clearances.push_back(r.clearance.minDistance());
    times_near.push_back(r.clearance.timeNear());
    replan_ms.insert(replan_ms.end(), r.replan_ms.begin(), r.replan_ms.end());
    outcomes.insert(outcomes.end(), r.replan_outcomes.begin(), r.replan_outcomes.end());
    improve_ms.insert(improve_ms.end(), r.improve_ms.begin(), r.improve_ms.end());
  }
};

// The episodes of `settings` for seeds 0 .. seeds - 1; `what` names them in the progress.
EpisodeSamples runEpisodes(const World& world, EpisodeSettings settings, const long seeds,
                           const std::string& what) {
  EpisodeSamples samples;
  forEachSeed(what, seeds, [&](const long seed) {
    settings.seed = static_cast<unsigned long>(seed);
    for (const EpisodeResult& result : runEpisodeOnce(world, settings)) samples.add(result);
  });
  return samples;
}

// One robot's episode as `experiment episode` prints it, after the fields `line` has.
JsonObject& episodeJson(JsonObject& line, const EpisodeResult& r, const EpisodeSettings& settings) {
  return line.add("reached_goal", r.reached_goal)
      .add("collisions", r.collisions)
      .add("min_clearance_m", r.clearance.minDistance())
      .add("min_clearance_obstacle", r.clearance.minObstacle())
      .add("min_clearance_time_s", r.clearance.minTime())
      .add("time_within_0.3m_s", r.clearance.timeNear())
      .add("sim_time_s", r.sim_time)
      .add("wall_time_s", r.wall_time)
      .add("path_length", r.path_length)
      .add("replans", r.replans)
      .add("first_plan_ms", r.first_plan_ms)
      .addRaw("replan_ms",
              quantilesJson(r.replan_ms, {{"median", 0.5}, {"p99", 0.99}, {"max", 1.0}}))
      .addRaw("replans_by_outcome", byOutcome(r.replan_ms, r.replan_outcomes))
      .addRaw("improve_ms",
              quantilesJson(r.improve_ms, {{"median", 0.5}, {"p99", 0.99}, {"max", 1.0}}))
      .add("improvements", r.improvements)
      .add("algorithm", settings.supervisor.algorithm)
      .add("seed", static_cast<long>(settings.seed))
      .add("last_replan_reason", r.last_reason.toString());
}

// One row of the table: `algorithm` at `budget` iterations per plan.
std::string table2Row(const std::string& world, const std::string& algorithm, const long budget,
                      const long seeds, const EpisodeSamples& s) {
  JsonObject row;
  row.add("table", 2)
      .add("world", world)
      .add("algorithm", algorithm)
      .add("iterations", budget)
      .add("seeds", seeds)
      .add("reached", s.reached)
      .add("collisions", s.collisions)
      .add("episodes_with_collisions", s.with_collisions)
      .addRaw("min_clearance_m",
              quantilesJson(s.clearances, {{"min", 0.0}, {"p10", 0.1}, {"median", 0.5}}))
      .addRaw("time_within_0.3m_s", quantilesJson(s.times_near, {{"median", 0.5}, {"max", 1.0}}));
  const std::initializer_list<Statistic> spread{Statistic::kMean, Statistic::kSd,
                                                Statistic::kMedian};
  addStatistics(row, "time_to_goal", summarize(s.times), spread);
  addStatistics(row, "path_length", summarize(s.path_lengths), spread)
      .add("replans", static_cast<long>(s.replan_ms.size()))
      .add("replan_ms_median", quantile(s.replan_ms, 0.5))
      .add("replan_ms_p99", quantile(s.replan_ms, 0.99))
      .add("replan_ms_max", quantile(s.replan_ms, 1.0))
      .addRaw("replans_by_outcome", byOutcome(s.replan_ms, s.outcomes))
      .add("improve_ms_median", quantile(s.improve_ms, 0.5))
      .add("improve_ms_p99", quantile(s.improve_ms, 0.99));
  return row.str();
}

}  // namespace

int runEpisode(const std::vector<std::string>& args) {
  const Arguments arguments(args, withCommon({"world", "algorithm", "iterations", "seed"}),
                            kCommonFlags);
  const World world = loadWorld(arguments.text("world"));
  EpisodeSettings settings;
  setAlgorithm(settings,
               arguments.has("algorithm") ? arguments.text("algorithm") : "modified_rrt_star");
  settings.supervisor.iterations =
      positiveCount(arguments.number("iterations", 1000), "iterations");
  settings.seed = static_cast<unsigned long>(arguments.number("seed", 0));
  readCommon(arguments, settings);

  const std::vector<EpisodeResult> results = runEpisodeOnce(world, settings);
  for (size_t i = 0; i < results.size(); ++i) {
    JsonObject line;
    if (results.size() > 1)
      line.add("robot", results[i].robot).add("namespace", world.robots[i].ns);
    std::cout << episodeJson(line, results[i], settings).str() << std::endl;
  }
  return 0;
}

int runTable2(const std::vector<std::string>& args) {
  const Arguments arguments(args, withCommon({"world", "seeds", "iterations", "algorithms"}),
                            kCommonFlags);
  const World world = loadWorld(arguments.text("world"));
  const long seeds = positiveCount(arguments.number("seeds", 20), "seeds");
  const std::vector<long> budgets = iterationBudgets(arguments, Budgets::kSeparate);
  // The report's two (modified_informed_rrt_star on request).
  const std::vector<std::string> algorithms =
      algorithmList(arguments, {"drrt", "modified_rrt_star"});
  EpisodeSettings settings;
  readCommon(arguments, settings);
  settings.log_collisions = false;
  for (const std::string& algorithm : algorithms) {
    setAlgorithm(settings, algorithm);
    for (const long budget : budgets) {
      settings.supervisor.iterations = budget;
      const std::string what = "table2: " + algorithm + " " + std::to_string(budget);
      std::cout << table2Row(world.name, algorithm, budget, seeds,
                             runEpisodes(world, settings, seeds, what))
                << std::endl;
    }
  }
  return 0;
}

}  // namespace rrt_replanner::experiment
