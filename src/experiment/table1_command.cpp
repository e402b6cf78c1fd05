// experiment table1: the report's Table 1 (static world: cost and time of RRT and RRT* at 1000,
// 2500 and 5000 iterations) over K seeds, against the optimum reference, and with --with-ompl
// OMPL's RRT and RRTstar on the same problem, through the same checker, in the same run
// (--measure budget, table1_budget.h). --measure anytime: every planner, ours and OMPL's, within
// a time limit: the times to the first solution and to 1.10, 1.05 and 1.02 times the achievable
// optimum, and the median cost against time, drawn with --plot (anytime.h). Each (planner, seed)
// run is one record (printed with --records); the rows aggregate the records. --jobs N runs the
// budget measure's seeds in N worker processes (the anytime measure's in this one: its times are
// its result, and side by side they would share the cores).
#include <iostream>
#include <numeric>

#include "anytime.h"
#include "anytime_plot.h"
#include "batch_grid.h"
#include "batch_pool.h"
#include "commands.h"
#include "ompl_bridge.h"
#include "picture_surface.h"
#include "static_planning.h"
#include "sweep.h"
#include "table1_budget.h"

namespace rrt_replanner::experiment {
namespace {

struct Table1Options {
  long seeds{20};
  std::vector<std::string> algorithms;
  bool budget{true}, anytime{false};  // --measure budget,anytime
  bool with_ompl{false}, records{false};
  std::vector<std::string> ompl_planners;
  double time_limit_s{1.0};
  std::string plot;  // empty: none
  long jobs{1};      // worker processes for the budget measure's seeds (batch_pool.h)
};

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

// --measure, --time-limit, --ompl-planners, --plot: the anytime measure's options.
void readAnytimeOptions(const Arguments& arguments, Table1Options& options) {
  if (arguments.has("measure")) {
    options.budget = options.anytime = false;
    for (const std::string& measure : arguments.list("measure")) {
      if (measure != "budget" && measure != "anytime") {
        throw UsageError("--measure: unknown measure '" + measure + "' (budget, anytime)");
      }
      (measure == "budget" ? options.budget : options.anytime) = true;
    }
  }
  options.time_limit_s = arguments.number("time-limit", options.time_limit_s);
  if (!(options.time_limit_s > 0.0)) throw UsageError("--time-limit must be > 0 (seconds)");
  options.ompl_planners = omplPlannerNames();
  if (arguments.has("ompl-planners")) {
    if (!options.with_ompl) throw UsageError("--ompl-planners needs --with-ompl");
    options.ompl_planners = arguments.list("ompl-planners");
    checkOmplPlannerNames(options.ompl_planners);
  }
  if (arguments.has("plot")) {
    options.plot = arguments.text("plot");
    if (!options.anytime) throw UsageError("--plot needs --measure anytime");
    if (!pictureFormat(options.plot)) throw UsageError("--plot: the name must end in .png or .svg");
  }
}

Table1Options readOptions(const Arguments& arguments) {
  Table1Options options;
  options.seeds = integerOption(arguments, "seeds", options.seeds, 1);
  options.algorithms = table1Algorithms(arguments);
  options.with_ompl = arguments.flag("with-ompl");
  options.records = arguments.flag("records");
  options.jobs = BatchOptions::read(arguments).jobs;
  readAnytimeOptions(arguments, options);
  return options;
}

void printBudgetRows(const StaticPlanning& setup, const Table1Options& options,
                     const std::vector<long>& budgets, const OptimumReference& optimum) {
  const std::string& world = setup.world.name;
  for (const std::string& algorithm : options.algorithms) {
    std::vector<size_t> seeds(static_cast<size_t>(options.seeds));
    std::iota(seeds.begin(), seeds.end(), 0);
    const BatchWork work{
        [&](const size_t seed) {
          return runBudgetRecord(setup, algorithm, static_cast<long>(seed), budgets,
                                 options.with_ompl)
              .json(world);
        },
        [&](const size_t seed) { return algorithm + " seed " + std::to_string(seed); },
        "table1: " + algorithm};
    std::vector<BudgetRecord> records;
    for (const std::string& text : runUnits(seeds, options.jobs, work)) {
      records.push_back(BudgetRecord::fromJson(JsonValue::parse(text)));
      if (options.records) std::cout << text << std::endl;
    }
    for (size_t i = 0; i < budgets.size(); ++i) {
      std::cout << budgetRow(world, records, i, optimum) << std::endl;
    }
  }
}

// The rows and curves of every planner, ours then OMPL's; the curves for the plot.
std::vector<AnytimeCurve> printAnytimeRows(const StaticPlanning& setup,
                                           const Table1Options& options,
                                           const OptimumReference& optimum) {
  const std::string& world = setup.world.name;
  const double target = anytimeLevels().back() * optimum.achievable;
  std::vector<std::pair<std::string, bool>> planners;  // (name, OMPL's)
  for (const std::string& a : options.algorithms) planners.emplace_back(a, false);
  if (options.with_ompl) {
    for (const std::string& p : options.ompl_planners) planners.emplace_back(p, true);
  }
  std::vector<AnytimeCurve> curves;
  for (const auto& [planner, ompl] : planners) {
    std::vector<AnytimeRecord> records;
    forEachSeed("table1 anytime: " + planner, options.seeds, [&](const long seed) {
      const auto s = static_cast<unsigned long>(seed);
      records.push_back(ompl ? runOmplAnytime(setup, planner, s, options.time_limit_s, target)
                             : runOursAnytime(setup, planner, s, options.time_limit_s, target));
      if (options.records) std::cout << records.back().json(world) << std::endl;
    });
    std::cout << anytimeRow(world, records, optimum) << std::endl;
    curves.push_back(anytimeCurve(records));
    std::cout << curveJson(world, curves.back()) << std::endl;
  }
  return curves;
}

}  // namespace

int runTable1(const std::vector<std::string>& args) {
  std::set<std::string> allowed = staticPlanningOptions();
  allowed.insert({"seeds", "iterations", "algorithms", "measure", "time-limit", "ompl-planners",
                  "plot", "jobs"});
  const Arguments arguments(args, allowed, {"with-ompl", "records"});
  const StaticPlanning setup(arguments);
  const Table1Options options = readOptions(arguments);
  const std::vector<long> budgets = iterationBudgets(arguments, Budgets::kGrown);

  const OptimumReference optimum = setup.optimum();
  std::cerr << "table1: " << setup.world.name << ", optimum " << optimum.lower_bound << " .. "
            << optimum.achievable << " m, " << options.seeds << " seeds" << std::endl;
  if (options.budget) printBudgetRows(setup, options, budgets, optimum);
  if (!options.anytime) return 0;
  const std::vector<AnytimeCurve> curves = printAnytimeRows(setup, options, optimum);
  if (!options.plot.empty()) {
    const std::string title =
        setup.world.name + ": median over " + std::to_string(options.seeds) + " seeds";
    drawAnytimePlot(AnytimePlot{title, curves, optimum.achievable}, options.plot);
  }
  return 0;
}

}  // namespace rrt_replanner::experiment
