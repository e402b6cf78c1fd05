// experiment plan: one planner run on a static world (walls and blocks), optionally drawn.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>

#include "commands.h"
#include "json_writer.h"
#include "picture.h"
#include "static_planning.h"

namespace rrt_replanner::experiment {
namespace {

std::string pathJson(const std::vector<Pose2>& path) {
  std::string json = "[";
  for (size_t i = 0; i < path.size(); ++i) {
    json += (i ? ", [" : "[") + JsonObject::number(path[i].x) + ", " +
            JsonObject::number(path[i].y) + ", " + JsonObject::number(path[i].yaw) + "]";
  }
  return json + "]";
}

std::string fixed(const double value, const int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

// A start or goal that cannot be planned from, told apart from running out of iterations.
PlannerStatus outcome(const StaticPlanning& setup, const PlannerStatus status) {
  if (status == PlannerStatus::kNoSolutionYet &&
      goalProvablyUnreachable(
          setup.world, setup.world.robot().footprint.inflated(setup.checker_params.margin),
          Point2{setup.problem.start.x, setup.problem.start.y}, setup.problem.goal)) {
    return PlannerStatus::kGoalUnreachable;
  }
  return status;
}

std::string planJson(const Planner& planner, const PlannerStatus status, const double time_ms,
                     const std::string& algorithm, const long seed) {
  return JsonObject()
      .add("solved", status == PlannerStatus::kSolved)
      .add("status", toString(status))
      .add("cost", planner.bestCost())
      .addRaw("path", pathJson(planner.bestPath()))
      .add("iterations", planner.iterations())
      .add("nodes", planner.tree().size())
      .add("time_ms", time_ms)
      .add("algorithm", algorithm)
      .add("seed", seed)
      .str();
}

// The world, the tree, the path and the optimum reference, with a legend, into `file`.
void drawPlan(const StaticPlanning& setup, const Planner& planner, const PlannerStatus status,
              const std::string& algorithm, const long seed, const std::string& file) {
  const OptimumReference optimum = setup.optimum();
  PictureContent picture;
  picture.world = &setup.world;
  picture.tree = &planner.tree();
  picture.path = planner.bestPath();
  picture.reference = optimum.achievable_path.points;
  picture.footprint = setup.world.robot().footprint.inflated(setup.checker_params.margin);
  picture.start = setup.problem.start;
  picture.goal = setup.problem.goal;
  picture.goal_tolerance = setup.params.goal_tolerance;
  picture.legend = {
      setup.world.name + ": " + algorithm,
      "iterations " + std::to_string(planner.iterations()) + ", seed " + std::to_string(seed),
      status == PlannerStatus::kSolved ? "cost " + fixed(planner.bestCost(), 2) + " m"
                                       : toString(status),
      "optimum " + fixed(optimum.lower_bound, 2) + " .. " + fixed(optimum.achievable, 2) + " m",
      "nodes " + std::to_string(planner.tree().size())};
  drawPicture(picture, file);
  std::cerr << "experiment: picture written to " << file << std::endl;
}

}  // namespace

int runPlan(const std::vector<std::string>& args) {
  std::set<std::string> options = staticPlanningOptions();
  options.insert({"algorithm", "iterations", "seed", "picture"});
  const Arguments arguments(args, options);
  const StaticPlanning setup(arguments);
  const std::string algorithm = arguments.text("algorithm");
  const long iterations = integerOption(arguments, "iterations", 5000, 1);
  const long seed = integerOption(arguments, "seed", 0, 0);
  if (arguments.has("picture") && !pictureFormat(arguments.text("picture"))) {
    throw UsageError("--picture '" + arguments.text("picture") +
                     "': the name must end in .png or .svg");
  }

  std::mt19937_64 rng(static_cast<unsigned long>(seed));
  std::unique_ptr<Planner> planner;
  try {
    planner = makePlanner(algorithm, setup.checker, setup.problem, setup.params, rng);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  const auto begin = std::chrono::steady_clock::now();
  const PlannerStatus searched = planner->solve(Termination{iterations});
  const double time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  const PlannerStatus status = outcome(setup, searched);
  std::cout << planJson(*planner, status, time_ms, algorithm, seed) << std::endl;
  // A start or goal that cannot be planned from is bad input: the JSON says which, and so does
  // the one-line reason and the exit status. Running out of iterations is a result, not an error.
  const bool bad_problem =
      status != PlannerStatus::kSolved && status != PlannerStatus::kNoSolutionYet;
  if (bad_problem) std::cerr << "experiment: plan: " << toString(status) << std::endl;
  if (arguments.has("picture")) {
    drawPlan(setup, *planner, status, algorithm, seed, arguments.text("picture"));
  }
  return bad_problem ? 2 : 0;
}

}  // namespace rrt_replanner::experiment
