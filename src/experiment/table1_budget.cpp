#include "table1_budget.h"

#include <chrono>
#include <random>

#include "json_writer.h"
#include "ompl_bridge.h"
#include "statistics.h"
#include "statistics_json.h"

namespace rrt_replanner::experiment {
namespace {

struct Samples {
  std::vector<double> costs;  // solved runs only
  std::vector<double> times_ms;
  int solved{0};

  void add(const BudgetRun& run) {
    times_ms.push_back(run.time_ms);
    if (run.solved) ++solved, costs.push_back(run.cost);
  }
};

// How many runs cost at most (1 + fraction) times the reference.
int withinOf(const std::vector<double>& costs, const double reference, const double fraction) {
  int count = 0;
  for (const double c : costs) count += c <= (1.0 + fraction) * reference ? 1 : 0;
  return count;
}

std::string runsJson(const std::vector<BudgetRun>& runs) {
  std::string json = "[";
  for (size_t i = 0; i < runs.size(); ++i) {
    JsonObject run;
    run.add("iterations", runs[i].iterations)
        .add("solved", runs[i].solved)
        .addRaw("cost", exactNumber(runs[i].cost))
        .addRaw("time_ms", exactNumber(runs[i].time_ms));
    json += (i > 0 ? ", " : "") + run.str();
  }
  return json + "]";
}

std::vector<BudgetRun> runsFrom(const JsonValue& json) {
  std::vector<BudgetRun> runs;
  for (const JsonValue& run : json.items()) {
    runs.push_back({run.at("iterations").integer(), run.at("solved").boolean(),
                    run.at("cost").exactNumber(), run.at("time_ms").exactNumber()});
  }
  return runs;
}

std::vector<BudgetRun> runOurs(const StaticPlanning& setup, const std::string& algorithm,
                               const unsigned long seed, const std::vector<long>& budgets) {
  std::mt19937_64 rng(seed);
  auto planner = makePlanner(algorithm, setup.checker, setup.problem, setup.params, rng);
  std::vector<BudgetRun> runs;
  double elapsed_ms = 0.0;
  long done = 0;
  for (const long budget : budgets) {
    const auto begin = std::chrono::steady_clock::now();
    const PlannerStatus status = planner->solve(Termination{budget - done});
    elapsed_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
    done = budget;
    if (status != PlannerStatus::kSolved && status != PlannerStatus::kNoSolutionYet) {
      throw UsageError(std::string("table1: ") + toString(status));
    }
    runs.push_back({budget, status == PlannerStatus::kSolved, planner->bestCost(), elapsed_ms});
  }
  return runs;
}

}  // namespace

const char* omplPeer(const std::string& algorithm) {
  return algorithm == "rrt" ? "RRT" : "RRTstar";
}

std::string BudgetRecord::json(const std::string& world) const {
  JsonObject row;
  row.add("table", 1)
      .add("record", "budget")
      .add("world", world)
      .add("algorithm", algorithm)
      .add("seed", seed)
      .addRaw("ours", runsJson(ours));
  if (!ompl_planner.empty()) row.add("ompl_planner", ompl_planner).addRaw("ompl", runsJson(ompl));
  return row.str();
}

BudgetRecord BudgetRecord::fromJson(const JsonValue& json) {
  BudgetRecord record{
      json.at("algorithm").string(), json.at("seed").integer(), runsFrom(json.at("ours")), "", {}};
  for (const auto& [key, value] : json.members()) {
    if (key == "ompl_planner") record.ompl_planner = value.string();
    if (key == "ompl") record.ompl = runsFrom(value);
  }
  return record;
}

BudgetRecord runBudgetRecord(const StaticPlanning& setup, const std::string& algorithm,
                             const long seed, const std::vector<long>& budgets,
                             const bool with_ompl) {
  BudgetRecord record{algorithm, seed, runOurs(setup, algorithm, seed, budgets), "", {}};
  if (!with_ompl) return record;
  record.ompl_planner = omplPeer(algorithm);
  for (const long budget : budgets) {
    OmplBudget ompl_budget;
    ompl_budget.iterations = budget;
    const OmplRun run = runOmpl(record.ompl_planner, setup.checker, setup.problem, setup.params,
                                ompl_budget, static_cast<unsigned long>(seed));
    record.ompl.push_back({budget, run.solved, run.solved ? run.cost : 0.0, run.time_ms});
  }
  return record;
}

std::string budgetRow(const std::string& world, const std::vector<BudgetRecord>& records,
                      const size_t budget_index, const OptimumReference& optimum) {
  Samples ours, ompl;
  for (const BudgetRecord& r : records) {
    ours.add(r.ours.at(budget_index));
    if (!r.ompl.empty()) ompl.add(r.ompl.at(budget_index));
  }
  const BudgetRecord& first = records.front();
  const Summary cost = summarize(ours.costs);
  const Summary time = summarize(ours.times_ms);
  JsonObject row;
  row.add("table", 1)
      .add("measure", "budget")
      .add("world", world)
      .add("algorithm", first.algorithm)
      .add("iterations", first.ours.at(budget_index).iterations)
      .add("seeds", static_cast<long>(records.size()))
      .add("solved", ours.solved);
  addStatistics(row, "cost", cost,
                {Statistic::kMean, Statistic::kSd, Statistic::kMin, Statistic::kMax});
  addStatistics(row, "time_ms", time, {Statistic::kMean, Statistic::kMedian})
      .add("optimum_lower_bound", optimum.lower_bound)
      .add("optimum_achievable", optimum.achievable)
      .add("cost_over_achievable", cost.mean / optimum.achievable - 1.0)
      .add("within_2pct", withinOf(ours.costs, optimum.achievable, 0.02))
      .add("within_5pct", withinOf(ours.costs, optimum.achievable, 0.05));
  if (!first.ompl_planner.empty()) {
    const Summary ompl_cost = summarize(ompl.costs);
    const Summary ompl_time = summarize(ompl.times_ms);
    row.add("ompl_planner", first.ompl_planner).add("ompl_solved", ompl.solved);
    addStatistics(row, "ompl_cost", ompl_cost, {Statistic::kMean, Statistic::kSd});
    addStatistics(row, "ompl_time_ms", ompl_time, {Statistic::kMedian})
        .add("ompl_cost_over_achievable", ompl_cost.mean / optimum.achievable - 1.0)
        .add("time_ratio_vs_ompl", time.median / ompl_time.median)
        .add("cost_ratio_vs_ompl", cost.mean / ompl_cost.mean);
  }
  return row.str();
}

}  // namespace rrt_replanner::experiment
