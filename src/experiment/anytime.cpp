#include "anytime.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "json_writer.h"
#include "ompl_bridge.h"
#include "statistics.h"

namespace rrt_replanner::experiment {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kCurveStartMs = 0.1;
constexpr int kCurvePoints = 41;

double millisecondsSince(const std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
      .count();
}

// {"reached": N, "min": ..., "p25": ..., "median": ..., "p75": ..., "max": ...}
std::string reachJson(const std::vector<double>& times_ms) {
  const long reached = std::count_if(times_ms.begin(), times_ms.end(),
                                     [](const double t) { return std::isfinite(t); });
  JsonObject json;
  json.add("reached", reached);
  for (const auto& [name, p] : {std::pair<const char*, double>{"min", 0.0},
                                {"p25", 0.25},
                                {"median", 0.5},
                                {"p75", 0.75},
                                {"max", 1.0}}) {
    json.add(name, quantile(times_ms, p));
  }
  return json.str();
}

std::string numberArray(const std::vector<double>& values) {
  std::string json = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    json += (i > 0 ? ", " : "") + JsonObject::number(values[i]);
  }
  return json + "]";
}

// "1.02x" for 1.02.
std::string levelName(const double level) {
  std::ostringstream name;
  name.precision(2);
  name << std::fixed << level << "x";
  return name.str();
}

// {"table": 1, KIND: WHAT, "world", "planner", "library"}: how each line starts.
JsonObject plannerJson(const char* kind, const char* what, const std::string& world,
                       const std::string& planner, const bool ompl) {
  JsonObject json;
  json.add("table", 1)
      .add(kind, what)
      .add("world", world)
      .add("planner", planner)
      .add("library", ompl ? "ompl" : "ours");
  return json;
}

}  // namespace

const std::vector<double>& anytimeLevels() {
  static const std::vector<double> levels{1.10, 1.05, 1.02};
  return levels;
}

std::string AnytimeRecord::json(const std::string& world) const {
  std::string steps = "[";
  for (size_t i = 0; i < trace.size(); ++i) {
    steps += (i > 0 ? ", [" : "[") + JsonObject::number(trace[i].time_ms) + ", " +
             JsonObject::number(trace[i].cost) + "]";
  }
  JsonObject row = plannerJson("record", "anytime", world, planner, ompl);
  row.add("seed", seed)
      .add("time_limit_s", time_limit_s)
      .add("solve_ms", solve_ms)
      .addRaw("trace", steps + "]");
  if (ompl) row.add("motion_checks", motion_checks).add("path_free", path_free);
  return row.str();
}

AnytimeRecord runOursAnytime(const StaticPlanning& setup, const std::string& algorithm,
                             const unsigned long seed, const double time_limit_s,
                             const double cost_target) {
  std::mt19937_64 rng(seed);
  const auto planner = makePlanner(algorithm, setup.checker, setup.problem, setup.params, rng);
  AnytimeRecord record{algorithm, false, static_cast<long>(seed), time_limit_s, {}};
  std::chrono::steady_clock::time_point begin;
  Termination termination;
  termination.seconds = time_limit_s;
  termination.after_iteration = [&] {
    const double cost = planner->bestCost();
    if (record.trace.empty() || cost < record.trace.back().cost) {
      noteImprovement(record.trace, millisecondsSince(begin), cost);
    }
    return cost <= cost_target;
  };
  begin = std::chrono::steady_clock::now();
  const PlannerStatus status = planner->solve(termination);
  record.solve_ms = millisecondsSince(begin);
  if (status != PlannerStatus::kSolved && status != PlannerStatus::kNoSolutionYet) {
    throw UsageError(std::string("table1: ") + toString(status));
  }
  noteImprovement(record.trace, record.solve_ms,
                  planner->bestCost());  // a planner without the hook
  return record;
}

AnytimeRecord runOmplAnytime(const StaticPlanning& setup, const std::string& planner,
                             const unsigned long seed, const double time_limit_s,
                             const double cost_target) {
  OmplBudget budget;
  budget.seconds = time_limit_s;
  budget.cost_target = cost_target;
  const OmplRun run = runOmpl(planner, setup.checker, setup.problem, setup.params, budget, seed);
  AnytimeRecord record{planner, true, static_cast<long>(seed), time_limit_s, run.trace};
  record.solve_ms = run.time_ms;
  record.motion_checks = run.motion_checks;
  record.path_free = run.path_free;
  return record;
}

std::string anytimeRow(const std::string& world, const std::vector<AnytimeRecord>& records,
                       const OptimumReference& optimum) {
  const AnytimeRecord& first = records.front();
  JsonObject row = plannerJson("measure", "anytime", world, first.planner, first.ompl);
  row.add("seeds", static_cast<long>(records.size()))
      .add("time_limit_s", first.time_limit_s)
      .add("optimum_lower_bound", optimum.lower_bound)
      .add("optimum_achievable", optimum.achievable);
  std::vector<double> to_first, final_costs;
  for (const AnytimeRecord& r : records) {
    to_first.push_back(timeToReach(r.trace, kInfinity));
    final_costs.push_back(r.trace.empty() ? kInfinity : r.trace.back().cost);
  }
  row.addRaw("time_to_first_ms", reachJson(to_first));
  for (const double level : anytimeLevels()) {
    std::vector<double> to_level;
    for (const AnytimeRecord& r : records) {
      to_level.push_back(timeToReach(r.trace, level * optimum.achievable));
    }
    row.addRaw("time_to_" + levelName(level) + "_ms", reachJson(to_level));
  }
  row.add("final_cost_median", quantile(final_costs, 0.5))
      .add("final_cost_min", quantile(final_costs, 0.0));
  if (first.ompl) {
    long free = 0, checks = 0;
    for (const AnytimeRecord& r : records) free += r.path_free, checks += r.motion_checks;
    row.add("paths_free", free)
        .add("motion_checks_mean",
             static_cast<double>(checks) / static_cast<double>(records.size()));
  }
  return row.str();
}

AnytimeCurve anytimeCurve(const std::vector<AnytimeRecord>& records) {
  AnytimeCurve curve{records.front().planner, records.front().ompl, {}, {}};
  const double end_ms = 1000.0 * records.front().time_limit_s;
  const double ratio = std::pow(end_ms / kCurveStartMs, 1.0 / (kCurvePoints - 1));
  for (int i = 0; i < kCurvePoints; ++i) {
    const double t = kCurveStartMs * std::pow(ratio, i);
    std::vector<double> costs;
    for (const AnytimeRecord& r : records) costs.push_back(costAt(r.trace, t));
    curve.times_ms.push_back(t);
    curve.costs.push_back(quantile(costs, 0.5));
  }
  return curve;
}

std::string curveJson(const std::string& world, const AnytimeCurve& curve) {
  JsonObject row = plannerJson("measure", "anytime_curve", world, curve.planner, curve.ompl);
  row.addRaw("time_ms", numberArray(curve.times_ms))
      .addRaw("cost_median", numberArray(curve.costs));
  return row.str();
}

}  // namespace rrt_replanner::experiment
