// experiment table1: the report's Table 1 (static world: cost and time of RRT and RRT* at 1000,
// 2500 and 5000 iterations) over K seeds, against the optimum reference, and with --with-ompl
// OMPL's RRT and RRTstar on the same problem, through the same checker, in the same run.
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "commands.h"
#include "json_writer.h"
#include "ompl_bridge.h"
#include "static_planning.h"
#include "statistics.h"

namespace rrt_replanner::experiment {
namespace {

struct Samples {
  std::vector<double> costs;  // solved runs only
  std::vector<double> times_ms;
  int solved{0};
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
    Samples& s = out[budget];
    s.times_ms.push_back(elapsed_ms);
    if (status == PlannerStatus::kSolved) {
      ++s.solved;
      s.costs.push_back(planner->bestCost());
    } else if (status != PlannerStatus::kNoSolutionYet) {
      throw UsageError(std::string("table1: ") + toString(status));
    }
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

}  // namespace

int runTable1(const std::vector<std::string>& args) {
  std::set<std::string> options = staticPlanningOptions();
  options.insert({"seeds", "iterations", "algorithms"});
  const Arguments arguments(args, options, {"with-ompl"});
  const StaticPlanning setup(arguments);
  const long seeds = integerOption(arguments, "seeds", 20, 1);
  std::vector<long> budgets{1000, 2500, 5000};
  if (arguments.has("iterations")) {
    budgets.clear();
    for (const std::string& item : arguments.list("iterations")) {
      const double value = parseNumber(item, "--iterations");
      if (!(value >= 1.0) || value != std::floor(value) ||
          (!budgets.empty() && value <= budgets.back())) {
        throw UsageError("--iterations expects increasing positive integers, got '" +
                         arguments.text("iterations") + "'");
      }
      budgets.push_back(static_cast<long>(value));
    }
  }
  std::vector<std::string> algorithms{"rrt", "rrt_star"};
  if (arguments.has("algorithms")) algorithms = arguments.list("algorithms");
  for (const std::string& algorithm : algorithms) {
    bool known = false;
    for (const std::string& name : staticPlannerNames()) known = known || name == algorithm;
    if (!known) throw UsageError("unknown algorithm '" + algorithm + "'");
  }
  const bool with_ompl = arguments.flag("with-ompl");

  const OptimumReference optimum = setup.optimum();
  std::cerr << "table1: " << setup.world.name << ", optimum " << optimum.lower_bound << " .. "
            << optimum.achievable << " m, " << seeds << " seeds" << std::endl;

  for (const std::string& algorithm : algorithms) {
    std::map<long, Samples> ours, ompl;
    for (long seed = 0; seed < seeds; ++seed) {
      runOurs(setup, algorithm, static_cast<unsigned long>(seed), budgets, ours);
      if (with_ompl) {
        for (const long budget : budgets) {
          const OmplRun run = runOmpl(omplPeer(algorithm), setup.checker, setup.problem,
                                      setup.params, budget, static_cast<unsigned long>(seed));
          Samples& s = ompl[budget];
          s.times_ms.push_back(run.time_ms);
          if (run.solved) ++s.solved, s.costs.push_back(run.cost);
        }
      }
      std::cerr << "table1: " << algorithm << " seed " << seed + 1 << "/" << seeds << "\r"
                << std::flush;
    }
    std::cerr << std::endl;
    for (const long budget : budgets) {
      const Summary cost = summarize(ours[budget].costs);
      const Summary time = summarize(ours[budget].times_ms);
      JsonObject row;
      row.add("table", 1)
          .add("world", setup.world.name)
          .add("algorithm", algorithm)
          .add("iterations", budget)
          .add("seeds", seeds)
          .add("solved", ours[budget].solved)
          .add("cost_mean", cost.mean)
          .add("cost_sd", cost.sd)
          .add("cost_min", cost.min)
          .add("cost_max", cost.max)
          .add("time_ms_mean", time.mean)
          .add("time_ms_median", time.median)
          .add("optimum_lower_bound", optimum.lower_bound)
          .add("optimum_achievable", optimum.achievable)
          .add("cost_over_achievable", cost.mean / optimum.achievable - 1.0)
          .add("within_2pct", withinOf(ours[budget].costs, optimum.achievable, 0.02))
          .add("within_5pct", withinOf(ours[budget].costs, optimum.achievable, 0.05));
      if (with_ompl) {
        const Summary ompl_cost = summarize(ompl[budget].costs);
        const Summary ompl_time = summarize(ompl[budget].times_ms);
        row.add("ompl_planner", omplPeer(algorithm))
            .add("ompl_solved", ompl[budget].solved)
            .add("ompl_cost_mean", ompl_cost.mean)
            .add("ompl_cost_sd", ompl_cost.sd)
            .add("ompl_time_ms_median", ompl_time.median)
            .add("ompl_cost_over_achievable", ompl_cost.mean / optimum.achievable - 1.0)
            .add("time_ratio_vs_ompl", time.median / ompl_time.median)
            .add("cost_ratio_vs_ompl", cost.mean / ompl_cost.mean);
      }
      std::cout << row.str() << std::endl;
    }
  }
  return 0;
}

}  // namespace rrt_replanner::experiment
