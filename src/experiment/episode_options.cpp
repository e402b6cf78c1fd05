#include "episode_options.h"

namespace rrt_replanner::experiment {

namespace {

const std::set<std::string> kEpisodeOptions{"max-sim-time",   "margin",        "horizon",
                                            "latency",        "max-linear",    "accel-noise",
                                            "manoeuvre-time", "reversal-time", "slow-distance"};

}  // namespace

const std::set<std::string> kEpisodeFlags{"no-shortcut", "no-back-off", "pursuit-only"};

std::set<std::string> withEpisodeOptions(std::set<std::string> options) {
  options.insert(kEpisodeOptions.begin(), kEpisodeOptions.end());
  return options;
}

std::vector<std::string> episodeArguments(const std::vector<std::string>& args) {
  std::vector<std::string> kept;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string name = args[i].rfind("--", 0) == 0 ? args[i].substr(2) : "";
    if (kEpisodeFlags.count(name) > 0) kept.push_back(args[i]);
    if (kEpisodeOptions.count(name) > 0 && i + 1 < args.size()) {
      kept.push_back(args[i]);
      kept.push_back(args[++i]);
    }
  }
  return kept;
}

void readEpisodeOptions(const Arguments& arguments, EpisodeSettings& settings) {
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

}  // namespace rrt_replanner::experiment
