// An episode as JSON (what `experiment episode` prints) and the report's Table 2 summed from
// episodes: what table2, sweep and merge print. A row is summed from EpisodeSamples, each read
// back from a record at full precision, so a row summed from a merge of shards, from worker
// processes or in one process is the same to the last digit.
#pragma once

#include <string>
#include <vector>

#include "batch_json.h"
#include "episode_runner.h"
#include "json_writer.h"

namespace rrt_replanner::experiment {

// What a table row takes from one robot's episode.
struct EpisodeSample {
  bool reached_goal{false};
  long collisions{0};
  double sim_time{0.0}, path_length{0.0}, min_clearance{0.0}, time_near{0.0};
  std::vector<double> replan_ms, improve_ms;
  std::vector<ReplanOutcome> outcomes;  // of each replan

  static EpisodeSample of(const EpisodeResult& result);
  // Every number with 17 significant digits, so that reading it back gives the same double.
  std::string exactJson() const;
  static EpisodeSample fromJson(const JsonValue& json);  // throws std::runtime_error
};

// What the episodes of one row came to, in the order they were added.
struct EpisodeSamples {
  std::vector<double> times, path_lengths;  // of the episodes that reached the goal
  std::vector<double> replan_ms, clearances, times_near, improve_ms;
  std::vector<ReplanOutcome> outcomes;
  long reached{0}, collisions{0}, with_collisions{0};

  void add(const EpisodeSample& sample);
};

// One robot's episode as `experiment episode` prints it, after the fields `line` has.
JsonObject& episodeJson(JsonObject& line, const EpisodeResult& r, const EpisodeSettings& settings);

// Robot r's line of an episode of `world`: with its "robot" and "namespace" first in a world
// of several robots.
JsonObject& episodeLine(JsonObject& line, const World& world,
                        const std::vector<EpisodeResult>& results, size_t r,
                        const EpisodeSettings& settings);

// Table 2's figures, after the fields that name the row.
JsonObject& addTable2Statistics(JsonObject& row, const EpisodeSamples& samples);

}  // namespace rrt_replanner::experiment
