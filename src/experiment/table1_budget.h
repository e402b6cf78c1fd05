// table1's budget measure (the report's Table 1): cost and time of a planner at each iteration
// budget, and with --with-ompl of its OMPL peer at the same budgets. One (algorithm, seed) run is
// one self-contained record; a row (one budget, over the seeds) is an aggregation of records.
#pragma once

#include <string>
#include <vector>

#include "batch_json.h"
#include "rrt_replanner/planning/optimum.h"
#include "static_planning.h"

namespace rrt_replanner::experiment {

struct BudgetRun {
  long iterations{0};
  bool solved{false};
  double cost{0.0};     // infinity when unsolved
  double time_ms{0.0};  // solve() only, cumulative over the budgets for ours
};

struct BudgetRecord {
  std::string algorithm;
  long seed{0};
  std::vector<BudgetRun> ours;  // one per budget, in the budgets' order
  std::string ompl_planner;     // empty without OMPL
  std::vector<BudgetRun> ompl;  // one per budget, or none

  // One JSON line: {"table": 1, "record": "budget", ...}, numbers exact (batch_json.h) so that
  // rows summed from records read back are the rows of the same runs in one process.
  std::string json(const std::string& world) const;
  static BudgetRecord fromJson(const JsonValue& json);
};

// OMPL's planner our `algorithm` is measured against at equal budgets.
const char* omplPeer(const std::string& algorithm);

// Our planner for `seed`: one planner grown through the budgets in turn (a second solve()
// continues the first), times cumulative: the same tree a fresh run with that budget grows.
// With `with_ompl` also its peer, afresh at each budget.
BudgetRecord runBudgetRecord(const StaticPlanning& setup, const std::string& algorithm, long seed,
                             const std::vector<long>& budgets, bool with_ompl);

// The row of the records' `budget_index`-th budget (records of one algorithm, all alike).
std::string budgetRow(const std::string& world, const std::vector<BudgetRecord>& records,
                      size_t budget_index, const OptimumReference& optimum);

}  // namespace rrt_replanner::experiment
