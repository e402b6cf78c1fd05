#include "episode_table.h"

#include <stdexcept>

#include "statistics.h"
#include "statistics_json.h"

namespace rrt_replanner::experiment {
namespace {

constexpr ReplanOutcome kOutcomes[] = {ReplanOutcome::kReused, ReplanOutcome::kSearched,
                                       ReplanOutcome::kFailed};

std::string exactArray(const std::vector<double>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i > 0 ? ", " : "") + exactNumber(values[i]);
  return out + "]";
}

std::vector<double> exactArrayFromJson(const JsonValue& json) {
  std::vector<double> values;
  for (const JsonValue& item : json.items()) values.push_back(item.exactNumber());
  return values;
}

ReplanOutcome outcomeFromName(const std::string& name) {
  for (const ReplanOutcome outcome : kOutcomes) {
    if (name == toString(outcome)) return outcome;
  }
  throw std::runtime_error("unknown replan outcome '" + name + "'");
}

// {"reused": {"replans": n, "ms_median": m}, "searched": ..., "failed": ...}: what the replans
// came to and what each kind cost (a median of all replans hides that they differ tenfold).
std::string byOutcome(const std::vector<double>& ms, const std::vector<ReplanOutcome>& outcomes) {
  JsonObject all;
  for (const ReplanOutcome outcome : kOutcomes) {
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

}  // namespace

EpisodeSample EpisodeSample::of(const EpisodeResult& r) {
  return EpisodeSample{r.reached_goal,
                       r.collisions,
                       r.sim_time,
                       r.path_length,
                       r.clearance.minDistance(),
                       r.clearance.timeNear(),
                       r.replan_ms,
                       r.improve_ms,
                       r.replan_outcomes};
}

std::string EpisodeSample::exactJson() const {
  std::string names = "[";
  for (size_t i = 0; i < outcomes.size(); ++i) {
    names += (i > 0 ? ", \"" : "\"") + std::string(toString(outcomes[i])) + "\"";
  }
  return JsonObject()
      .add("reached_goal", reached_goal)
      .add("collisions", collisions)
      .addRaw("sim_time_s", exactNumber(sim_time))
      .addRaw("path_length", exactNumber(path_length))
      .addRaw("min_clearance_m", exactNumber(min_clearance))
      .addRaw("time_within_0.3m_s", exactNumber(time_near))
      .addRaw("replan_ms", exactArray(replan_ms))
      .addRaw("replan_outcomes", names + "]")
      .addRaw("improve_ms", exactArray(improve_ms))
      .str();
}

EpisodeSample EpisodeSample::fromJson(const JsonValue& json) {
  EpisodeSample s;
  s.reached_goal = json.at("reached_goal").boolean();
  s.collisions = json.at("collisions").integer();
  s.sim_time = json.at("sim_time_s").exactNumber();
  s.path_length = json.at("path_length").exactNumber();
  s.min_clearance = json.at("min_clearance_m").exactNumber();
  s.time_near = json.at("time_within_0.3m_s").exactNumber();
  s.replan_ms = exactArrayFromJson(json.at("replan_ms"));
  s.improve_ms = exactArrayFromJson(json.at("improve_ms"));
  for (const JsonValue& name : json.at("replan_outcomes").items()) {
    s.outcomes.push_back(outcomeFromName(name.string()));
  }
  return s;
}

void EpisodeSamples::add(const EpisodeSample& r) {
  reached += r.reached_goal;
  collisions += r.collisions;
  with_collisions += r.collisions > 0;
  if (r.reached_goal) {
    times.push_back(r.sim_time);
    path_lengths.push_back(r.path_length);
  }
  clearances.push_back(r.min_clearance);
  times_near.push_back(r.time_near);
  replan_ms.insert(replan_ms.end(), r.replan_ms.begin(), r.replan_ms.end());
  outcomes.insert(outcomes.end(), r.outcomes.begin(), r.outcomes.end());
  improve_ms.insert(improve_ms.end(), r.improve_ms.begin(), r.improve_ms.end());
}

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

JsonObject& episodeLine(JsonObject& line, const World& world,
                        const std::vector<EpisodeResult>& results, const size_t r,
                        const EpisodeSettings& settings) {
  if (results.size() > 1) line.add("robot", results[r].robot).add("namespace", world.robots[r].ns);
  return episodeJson(line, results[r], settings);
}

JsonObject& addTable2Statistics(JsonObject& row, const EpisodeSamples& s) {
  row.add("reached", s.reached)
      .add("collisions", s.collisions)
      .add("episodes_with_collisions", s.with_collisions)
      .addRaw("min_clearance_m",
              quantilesJson(s.clearances, {{"min", 0.0}, {"p10", 0.1}, {"median", 0.5}}))
      .addRaw("time_within_0.3m_s", quantilesJson(s.times_near, {{"median", 0.5}, {"max", 1.0}}));
  const std::initializer_list<Statistic> spread{Statistic::kMean, Statistic::kSd,
                                                Statistic::kMedian};
  addStatistics(row, "time_to_goal", summarize(s.times), spread);
  return addStatistics(row, "path_length", summarize(s.path_lengths), spread)
      .add("replans", static_cast<long>(s.replan_ms.size()))
      .add("replan_ms_median", quantile(s.replan_ms, 0.5))
      .add("replan_ms_p99", quantile(s.replan_ms, 0.99))
      .add("replan_ms_max", quantile(s.replan_ms, 1.0))
      .addRaw("replans_by_outcome", byOutcome(s.replan_ms, s.outcomes))
      .add("improve_ms_median", quantile(s.improve_ms, 0.5))
      .add("improve_ms_p99", quantile(s.improve_ms, 0.99));
}

}  // namespace rrt_replanner::experiment
