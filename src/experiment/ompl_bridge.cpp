#include "ompl_bridge.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace rrt_replanner::experiment {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Pose2 poseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return Pose2{s->getX(), s->getY(), s->getYaw()};
}

// Our edge semantics (rotate, drive, rotate to the state's yaw) through our checker.
class CheckerMotionValidator : public ob::MotionValidator {
 public:
  CheckerMotionValidator(const ob::SpaceInformationPtr& si,
                         std::shared_ptr<const MotionChecker> checker)
      : ob::MotionValidator(si), checker_(std::move(checker)) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return !checker_->checkEdge(poseOf(s1), poseOf(s2)).collides;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    last_valid.second = 0.0;  // conservative: only the start is known to be valid
    return false;
  }

 private:
  std::shared_ptr<const MotionChecker> checker_;
};

// Within goal_tolerance of the goal position, any yaw (as our planners' goal region).
class GoalDisk : public ob::GoalSampleableRegion {
 public:
  GoalDisk(const ob::SpaceInformationPtr& si, const Point2& goal, const double tolerance)
      : ob::GoalSampleableRegion(si), goal_(goal) {
    setThreshold(tolerance);
  }
  double distanceGoal(const ob::State* state) const override {
    const Pose2 p = poseOf(state);
    return planarDistance(goal_, p);
  }
  void sampleGoal(ob::State* state) const override {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(goal_.x, goal_.y);
    s->setYaw(rng_.uniformReal(-M_PI, M_PI));
  }
  unsigned int maxSampleCount() const override { return 1000000; }

 private:
  Point2 goal_;
  mutable ompl::RNG rng_;
};

// Path length in the plane: rotations in place cost nothing, as in our planners.
class PlanarLength : public ob::PathLengthOptimizationObjective {
 public:
  using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const Pose2 a = poseOf(s1), b = poseOf(s2);
    return ob::Cost(planarDistance(a, b));
  }
};

}  // namespace

namespace {

OmplRun runHere(const std::string& planner_name,
                const std::shared_ptr<const MotionChecker>& checker, const PlanningProblem& problem,
                const PlannerParams& params, const long iterations) {
  const Box2 interior = checker->scene().arena().interior();
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, interior.min_x);
  bounds.setHigh(0, interior.max_x);
  bounds.setLow(1, interior.min_y);
  bounds.setHigh(1, interior.max_y);
  space->setBounds(bounds);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [checker](const ob::State* state) { return !checker->checkPose(poseOf(state)).collides; });
  si->setMotionValidator(std::make_shared<CheckerMotionValidator>(si, checker));
  si->setup();

  ob::ScopedState<ob::SE2StateSpace> start(space);
  start->setXY(problem.start.x, problem.start.y);
  start->setYaw(problem.start.yaw);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<GoalDisk>(si, problem.goal, params.goal_tolerance));
  pdef->setOptimizationObjective(std::make_shared<PlanarLength>(si));

  ob::PlannerPtr planner;
  if (planner_name == "RRT") {
    auto rrt = std::make_shared<og::RRT>(si);
    rrt->setRange(params.step_length);
    rrt->setGoalBias(params.goal_bias);
    planner = rrt;
  } else if (planner_name == "RRTstar") {
    auto rrt_star = std::make_shared<og::RRTstar>(si);
    rrt_star->setRange(params.step_length);
    rrt_star->setGoalBias(params.goal_bias);
    rrt_star->setKNearest(false);  // a radius, like ours
    planner = rrt_star;
  } else {
    throw std::invalid_argument("unknown OMPL planner '" + planner_name + "'");
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  ob::IterationTerminationCondition budget(static_cast<unsigned int>(iterations));
  const auto begin = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = planner->solve(budget);
  OmplRun run;
  run.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  run.solved = status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution();
  if (run.solved) {
    const auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (size_t i = 1; i < path->getStateCount(); ++i) {
      const Pose2 a = poseOf(path->getState(i - 1)), b = poseOf(path->getState(i));
      run.cost += planarDistance(a, b);
    }
  }
  return run;
}

}  // namespace

OmplRun runOmpl(const std::string& planner_name,
                const std::shared_ptr<const MotionChecker>& checker, const PlanningProblem& problem,
                const PlannerParams& params, const long iterations, const unsigned long seed) {
  if (planner_name != "RRT" && planner_name != "RRTstar") {
    throw std::invalid_argument("unknown OMPL planner '" + planner_name + "'");
  }
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("OMPL run: cannot create a pipe");
  std::cout.flush();
  std::cerr.flush();
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error("OMPL run: cannot fork");
  }
  if (child == 0) {
    close(fds[0]);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed) + 1);  // OMPL refuses seed 0
    const OmplRun run = runHere(planner_name, checker, problem, params, iterations);
    const bool written = write(fds[1], &run, sizeof(run)) == static_cast<ssize_t>(sizeof(run));
    _exit(written ? 0 : 1);
  }
  close(fds[1]);
  OmplRun run;
  const ssize_t got = read(fds[0], &run, sizeof(run));
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (got != static_cast<ssize_t>(sizeof(run)) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("OMPL run failed (" + planner_name + ", seed " + std::to_string(seed) +
                             ")");
  }
  return run;
}

}  // namespace rrt_replanner::experiment
