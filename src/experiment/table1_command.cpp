// experiment table1: the report's Table 1 (static world: cost and time of RRT and RRT* at 1000,
// 2500 and 5000 iterations) over K seeds, against the optimum reference, and with --with-ompl
// OMPL's RRT and RRTstar on the same problem, through the same checker, in the same run.
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <numeric>
#include <random>

#include "batch_grid.h"
#include "batch_json.h"
#include "batch_pool.h"
#include "commands.h"
#include "json_writer.h"
#include "ompl_bridge.h"
#include "static_planning.h"
#include "statistics.h"
#include "statistics_json.h"
#include "sweep.h"

namespace rrt_replanner::experiment {
namespace {

struct Samples {
  std::vector<double> costs;  // solved runs only
  std::vector<double> times_ms;
  int solved{0};

  void add(const double time_ms, const bool was_solved, const double cost) {
    times_ms.push_back(time_ms);
    if (was_solved) ++solved, costs.push_back(cost);
  }

  // Exact, so that the runs of a worker process add up as the same runs here (batch_pool.h).
  std::string json() const {
    std::string times, solved_costs;
    for (const double t : times_ms) times += (times.empty() ? "" : ", ") + exactNumber(t);
    for (const double c : costs)
      solved_costs += (solved_costs.empty() ? "" : ", ") + exactNumber(c);
    return JsonObject()
        .addRaw("times_ms", "[" + times + "]")
        .addRaw("costs", "[" + solved_costs + "]")
        .add("solved", solved)
        .str();
  }
  void add(const JsonValue& json) {
    for (const JsonValue& t : json.at("times_ms").items()) times_ms.push_back(t.exactNumber());
    for (const JsonValue& c : json.at("costs").items()) costs.push_back(c.exactNumber());
    solved += static_cast<int>(json.at("solved").integer());
  }
};

// Our planner for seed s: one planner grown through the budgets in turn (a second solve()
// continues the first), times cumulative: the same tree a fresh run with that budget grows.
void runOurs(const StaticPlanning& setup, const std::string& algorithm, const unsigned long seed,
             const std::vector<long>& budgets, std::map<long, Samples>& out) {
  std::mt19937_64 rng(seed);
  auto planner = makePlanner(algorithm, setup.checker, setup.problem, setup.params, rng);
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
    out[budget].add(elapsed_ms, status == PlannerStatus::kSolved, planner->bestCost());
  }
}

// How many runs cost at most (1 + fraction) times the reference.
int withinOf(const std::vector<double>& costs, const double reference, const double fraction) {
  int count = 0;
  for (const double c : costs) count += c <= (1.0 + fraction) * reference ? 1 : 0;
  return count;
}

const char* omplPeer(const std::string& algorithm) {
  return algorithm == "rrt" ? "RRT" : "RRTstar";
}

// --algorithms, each one of the static planners (the report's two by default).
std::vector<std::string> table1Algorithms(const Arguments& arguments) {
  const std::vector<std::string> algorithms = algorithmList(arguments, {"rrt", "rrt_star"});
  for (const std::string& algorithm : algorithms) {
    bool known = false;
    for (const std::string& name : staticPlannerNames()) known = known || name == algorithm;
    if (!known) throw UsageError("unknown algorithm '" + algorithm + "'");
  }
  return algorithms;
}

// The runs of one algorithm over the seeds, by budget: ours, and OMPL's peer with --with-ompl.
struct Runs {
  std::map<long, Samples> ours, ompl;
};

// Seed `seed`'s runs: ours, and OMPL's peer with --with-ompl, as {"ours": [budget's samples],
// "ompl": [...]}.
std::string runSeed(const StaticPlanning& setup, const std::string& algorithm, const size_t seed,
                    const std::vector<long>& budgets, const bool with_ompl) {
  Runs runs;
  runOurs(setup, algorithm, seed, budgets, runs.ours);
  std::string ours, ompl;
  for (const long budget : budgets) {
    ours += (ours.empty() ? "" : ", ") + runs.ours[budget].json();
    if (!with_ompl) continue;
    const OmplRun run =
        runOmpl(omplPeer(algorithm), setup.checker, setup.problem, setup.params, budget, seed);
    runs.ompl[budget].add(run.time_ms, run.solved, run.cost);
    ompl += (ompl.empty() ? "" : ", ") + runs.ompl[budget].json();
  }
  return JsonObject().addRaw("ours", "[" + ours + "]").addRaw("ompl", "[" + ompl + "]").str();
}

// The seeds in `jobs` processes, the runs added in the seeds' order.
Runs runSeeds(const StaticPlanning& setup, const std::string& algorithm, const long seeds,
              const std::vector<long>& budgets, const bool with_ompl, const long jobs) {
  std::vector<size_t> units(static_cast<size_t>(seeds));
  std::iota(units.begin(), units.end(), 0);
  const BatchWork work{
      [&](const size_t seed) { return runSeed(setup, algorithm, seed, budgets, with_ompl); },
      [&](const size_t seed) { return algorithm + " seed " + std::to_string(seed); },
      "table1: " + algorithm};
  Runs runs;
  for (const std::string& text : runUnits(units, jobs, work)) {
    const JsonValue seed = JsonValue::parse(text);
    for (size_t b = 0; b < budgets.size(); ++b) {
      runs.ours[budgets[b]].add(seed.at("ours").items().at(b));
      if (with_ompl) runs.ompl[budgets[b]].add(seed.at("ompl").items().at(b));
    }
  }
  return runs;
}

// One row of the table: `algorithm` at `budget`; `ompl`: its peer's runs, or null.
std::string table1Row(const std::string& world, const std::string& algorithm, const long budget,
                      const long seeds, const OptimumReference& optimum, const Samples& ours,
                      const Samples* ompl) {
  const Summary cost = summarize(ours.costs);
  const Summary time = summarize(ours.times_ms);
  JsonObject row;
  row.add("table", 1)
      .add("world", world)
      .add("algorithm", algorithm)
      .add("iterations", budget)
      .add("seeds", seeds)
      .add("solved", ours.solved);
  addStatistics(row, "cost", cost,
                {Statistic::kMean, Statistic::kSd, Statistic::kMin, Statistic::kMax});
  addStatistics(row, "time_ms", time, {Statistic::kMean, Statistic::kMedian})
      .add("optimum_lower_bound", optimum.lower_bound)
      .add("optimum_achievable", optimum.achievable)
      .add("cost_over_achievable", cost.mean / optimum.achievable - 1.0)
      .add("within_2pct", withinOf(ours.costs, optimum.achievable, 0.02))
      .add("within_5pct", withinOf(ours.costs, optimum.achievable, 0.05));
  if (ompl != nullptr) {
    const Summary ompl_cost = summarize(ompl->costs);
    const Summary ompl_time = summarize(ompl->times_ms);
    row.add("ompl_planner", omplPeer(algorithm)).add("ompl_solved", ompl->solved);
    addStatistics(row, "ompl_cost", ompl_cost, {Statistic::kMean, Statistic::kSd});
    addStatistics(row, "ompl_time_ms", ompl_time, {Statistic::kMedian})
        .add("ompl_cost_over_achievable", ompl_cost.mean / optimum.achievable - 1.0)
        .add("time_ratio_vs_ompl", time.median / ompl_time.median)
        .add("cost_ratio_vs_ompl", cost.mean / ompl_cost.mean);
  }
  return row.str();
}

}  // namespace

int runTable1(const std::vector<std::string>& args) {
  std::set<std::string> options = staticPlanningOptions();
  options.insert({"seeds", "iterations", "algorithms", "jobs"});
  const Arguments arguments(args, options, {"with-ompl"});
  const StaticPlanning setup(arguments);
  const long seeds = integerOption(arguments, "seeds", 20, 1);
  const std::vector<long> budgets = iterationBudgets(arguments, Budgets::kGrown);
  const std::vector<std::string> algorithms = table1Algorithms(arguments);
  const bool with_ompl = arguments.flag("with-ompl");
  const long jobs = BatchOptions::read(arguments).jobs;

  const OptimumReference optimum = setup.optimum();
  std::cerr << "table1: " << setup.world.name << ", optimum " << optimum.lower_bound << " .. "
            << optimum.achievable << " m, " << seeds << " seeds" << std::endl;

  for (const std::string& algorithm : algorithms) {
    const Runs runs = runSeeds(setup, algorithm, seeds, budgets, with_ompl, jobs);
    for (const long budget : budgets) {
      std::cout << table1Row(setup.world.name, algorithm, budget, seeds, optimum,
                             runs.ours.at(budget), with_ompl ? &runs.ompl.at(budget) : nullptr)
                << std::endl;
    }
  }
  return 0;
}

}  // namespace rrt_replanner::experiment
