// table1's anytime measure: for every planner, ours and OMPL's, each seed runs once within a time
// limit, recording each new best cost and when it came (AnytimeTrace); a run stops early once it
// reaches the last cost level. One (planner, seed) run is one self-contained record; the rows
// (times to the first solution and to each level, over the seeds) and the curves (median cost
// against time) are aggregations of records, so records made in other processes merge alike.
#pragma once

#include <string>
#include <vector>

#include "anytime_trace.h"
#include "rrt_replanner/planning/optimum.h"
#include "static_planning.h"

namespace rrt_replanner::experiment {

// The cost levels of the measure, as multiples of the achievable optimum (after the first
// solution, whatever its cost); a run stops at the last.
const std::vector<double>& anytimeLevels();

struct AnytimeRecord {
  std::string planner;  // our algorithm's name, or OMPL's planner's
  bool ompl{false};
  long seed{0};
  double time_limit_s{0.0};
  AnytimeTrace trace;
  double solve_ms{0.0};    // the whole solve(), until the limit or the last level
  long motion_checks{-1};  // OMPL: calls of our motion validator (-1: ours, not counted)
  bool path_free{true};    // OMPL: the solution's edges free under our checker

  // One JSON line: {"table": 1, "record": "anytime", ...}, the trace as [[time_ms, cost], ...].
  std::string json(const std::string& world) const;
};

// Our `algorithm` on `setup` with `seed`, stopped after `time_limit_s` or at `cost_target`.
AnytimeRecord runOursAnytime(const StaticPlanning& setup, const std::string& algorithm,
                             unsigned long seed, double time_limit_s, double cost_target);

// OMPL's `planner`, the same way, in a child process (ompl_bridge.h).
AnytimeRecord runOmplAnytime(const StaticPlanning& setup, const std::string& planner,
                             unsigned long seed, double time_limit_s, double cost_target);

// The row of one planner's records (all of the same planner and library): for the first solution
// and each level, how many seeds reached it and the quantiles of the time to it over all seeds,
// an unreached level counting as later than any time (null where a quantile falls on those).
std::string anytimeRow(const std::string& world, const std::vector<AnytimeRecord>& records,
                       const OptimumReference& optimum);

struct AnytimeCurve {
  std::string planner;
  bool ompl{false};
  std::vector<double> times_ms;  // log-spaced from 0.1 ms to the time limit
  std::vector<double> costs;     // median best cost over the seeds (infinity: half unsolved)
};

AnytimeCurve anytimeCurve(const std::vector<AnytimeRecord>& records);

// {"table": 1, "measure": "anytime_curve", ...}
std::string curveJson(const std::string& world, const AnytimeCurve& curve);

}  // namespace rrt_replanner::experiment
