#include "rrt_replanner/planning/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "rrt_replanner/planning/birrt_star.h"
#include "rrt_replanner/planning/bit_star.h"
#include "rrt_replanner/planning/rrt.h"
#include "rrt_replanner/planning/rrt_connect.h"
#include "rrt_replanner/planning/rrt_star.h"

namespace rrt_replanner {

const char* toString(const PlannerStatus status) {
  switch (status) {
    case PlannerStatus::kSolved:
      return "solved";
    case PlannerStatus::kNoSolutionYet:
      return "no_solution_yet";
    case PlannerStatus::kStartInCollision:
      return "start_in_collision";
    case PlannerStatus::kGoalInCollision:
      return "goal_in_collision";
    case PlannerStatus::kOutOfBounds:
      return "out_of_bounds";
    case PlannerStatus::kGoalUnreachable:
      return "goal_unreachable";
    case PlannerStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

PlannerStatus checkProblem(const MotionChecker& checker, const PlanningProblem& problem) {
  const Pose2& start = problem.start;
  const Point2& goal = problem.goal;
  if (!isFinite(start) || !std::isfinite(goal.x) || !std::isfinite(goal.y) ||
      !std::isfinite(problem.start_time)) {
    return PlannerStatus::kInvalidInput;
  }
  const Arena& arena = checker.scene().arena();
  if (!arena.contains(Point2{start.x, start.y}) || !arena.contains(goal)) {
    return PlannerStatus::kOutOfBounds;
  }
  if (checker.checkPose(start, problem.start_time).collides) {
    return PlannerStatus::kStartInCollision;
  }
  // The goal is a position: it is in collision only if no heading fits there.
  for (int k = 0; k < 16; ++k) {
    if (!checker.checkStaticPose(Pose2{goal.x, goal.y, k * M_PI / 8.0}).collides) {
      return PlannerStatus::kNoSolutionYet;
    }
  }
  return PlannerStatus::kGoalInCollision;
}

double shrinkingRadius(const PlannerParams& params, const double measure, const int n) {
  const double gamma = params.rewire_factor * std::sqrt(3.0) * std::sqrt(measure / M_PI);
  const double count = n + 1.0;
  return std::min(params.search_radius, gamma * std::sqrt(std::log(count) / count));
}

bool iterateWithin(const Termination& termination, const std::function<bool()>& iteration) {
  const auto begin = std::chrono::steady_clock::now();
  for (long i = 0; i < termination.iterations; ++i) {
    if (std::isfinite(termination.seconds) &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() >=
            termination.seconds) {
      return false;
    }
    if (iteration()) return true;
    if (termination.after_iteration && termination.after_iteration()) return true;
  }
  return false;
}

void PlannerParams::validate() const {
  const auto positive = [](const double value, const char* name) {
    if (!(std::isfinite(value) && value > 0.0)) {
      throw std::invalid_argument(std::string(name) + " must be positive and finite");
    }
  };
  positive(step_length, "step_length");
  positive(search_radius, "search_radius");
  positive(goal_tolerance, "goal_tolerance");
  positive(rewire_factor, "rewire_factor");
  if (!(goal_bias >= 0.0 && goal_bias < 1.0)) {
    throw std::invalid_argument("goal_bias must be in [0, 1)");
  }
}

std::vector<std::string> staticPlannerNames() {
  return {"rrt", "rrt_star", "informed_rrt_star", "bit_star", "rrt_connect", "birrt_star"};
}

std::unique_ptr<Planner> makePlanner(const std::string& algorithm,
                                     std::shared_ptr<const MotionChecker> checker,
                                     const PlanningProblem& problem, const PlannerParams& params,
                                     std::mt19937_64& rng) {
  if (algorithm == "rrt") return std::make_unique<Rrt>(std::move(checker), problem, params, rng);
  if (algorithm == "rrt_star") {
    // The report's RRT*: uniform samples and the fixed search radius, whatever the params say.
    PlannerParams p = params;
    p.informed = false;
    p.shrinking_radius = false;
    return std::make_unique<RrtStar>(std::move(checker), problem, p, rng);
  }
  if (algorithm == "informed_rrt_star") {
    PlannerParams p = params;
    p.informed = true;
    p.shrinking_radius = true;
    return std::make_unique<RrtStar>(std::move(checker), problem, p, rng);
  }
  if (algorithm == "bit_star")
    return std::make_unique<BitStar>(std::move(checker), problem, params, rng);
  if (algorithm == "rrt_connect") {
    return std::make_unique<RrtConnect>(std::move(checker), problem, params, rng);
  }
  if (algorithm == "birrt_star") {
    return std::make_unique<BiRrtStar>(std::move(checker), problem, params, rng);
  }
  std::string known;
  for (const std::string& name : staticPlannerNames()) known += (known.empty() ? "" : ", ") + name;
  throw std::invalid_argument("unknown algorithm '" + algorithm + "' (known: " + known + ")");
}

}  // namespace rrt_replanner
