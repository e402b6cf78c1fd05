#include "ompl_problem.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

namespace rrt_replanner::experiment {
namespace {

namespace ob = ompl::base;

// Our edge semantics (rotate, drive, rotate to the state's yaw) through our checker. It counts
// its calls: a planner that reports solutions without calling it would be checking motions of
// its own (an interpolation in SE(2)), not the robot's.
class CheckerMotionValidator : public ob::MotionValidator {
 public:
  CheckerMotionValidator(const ob::SpaceInformationPtr& si,
                         std::shared_ptr<const MotionChecker> checker)
      : ob::MotionValidator(si), checker_(std::move(checker)) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    ++calls_;
    return !checker_->checkEdge(poseOf(s1), poseOf(s2)).collides;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    last_valid.second = 0.0;  // conservative: only the start is known to be valid
    return false;
  }
  long calls() const { return calls_; }

 private:
  std::shared_ptr<const MotionChecker> checker_;
  mutable long calls_{0};
};

// Within goal_tolerance of the goal position, any yaw (as our planners' goal region). Its samples
// are kRimSamples states evenly spaced just inside the region's rim, in turn, each with a random
// yaw: OMPL's informed samplers take maxSampleCount() samples as the foci of their ellipses, and
// BIT*, ABIT* and AIT* end paths only at sampled goal states; a shortest path enters the region on
// its rim (the optimum reference's figures count that far), within a few millimetres of a sample.
class GoalDisk : public ob::GoalSampleableRegion {
 public:
  static constexpr unsigned int kRimSamples = 16;

  GoalDisk(const ob::SpaceInformationPtr& si, const Point2& goal, const double tolerance)
      : ob::GoalSampleableRegion(si), goal_(goal) {
    setThreshold(tolerance);
  }
  double distanceGoal(const ob::State* state) const override {
    const Pose2 p = poseOf(state);
    return planarDistance(goal_, p);
  }
  void sampleGoal(ob::State* state) const override {
    const double angle = 2.0 * M_PI * (next_sample_++ % kRimSamples) / kRimSamples;
    const double radius = 0.999 * threshold_;  // inside despite rounding
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(goal_.x + radius * std::cos(angle), goal_.y + radius * std::sin(angle));
    s->setYaw(rng_.uniformReal(-M_PI, M_PI));
  }
  unsigned int maxSampleCount() const override { return kRimSamples; }

 private:
  Point2 goal_;
  mutable unsigned int next_sample_{0};
  mutable ompl::RNG rng_;
};

// OMPL's direct informed sampler (one ellipse, foci the start and the goal's centre), its cost
// bounds raised by the goal region's radius: a path that enters the region for cost c ends within
// c + radius of the centre, so the ellipse keeps every state of a cheaper path (as our informed
// RRT* samples). With the goal's samples on the rim as foci instead, OMPL would reject samples
// among 16 overlapping ellipses.
class GoalRegionInformedSampler : public ob::InformedSampler {
 public:
  GoalRegionInformedSampler(const ob::ProblemDefinitionPtr& pdef, const unsigned int max_calls,
                            const Point2& goal, const double radius)
      : ob::InformedSampler(pdef, max_calls), radius_(radius) {
    const ob::SpaceInformationPtr& si = pdef->getSpaceInformation();
    auto centred = std::make_shared<ob::ProblemDefinition>(si);
    centred->addStartState(pdef->getStartState(0));
    ob::ScopedState<ob::SE2StateSpace> centre(si->getStateSpace());
    centre->setXY(goal.x, goal.y);
    centre->setYaw(0.0);
    centred->setGoalState(centre);
    centred->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    ellipse_ = std::make_shared<ob::PathLengthDirectInfSampler>(centred, max_calls);
  }
  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override {
    return ellipse_->sampleUniform(state, raised(max_cost));
  }
  bool sampleUniform(ob::State* state, const ob::Cost& min_cost,
                     const ob::Cost& max_cost) override {
    return ellipse_->sampleUniform(state, raised(min_cost), raised(max_cost));
  }
  bool hasInformedMeasure() const override { return true; }
  double getInformedMeasure(const ob::Cost& cost) const override {
    return ellipse_->getInformedMeasure(raised(cost));
  }

 private:
  ob::Cost raised(const ob::Cost& cost) const { return ob::Cost(cost.value() + radius_); }

  double radius_;
  ob::InformedSamplerPtr ellipse_;
};

// Path length in the plane: rotations in place cost nothing, as in our planners.
class PlanarLength : public ob::PathLengthOptimizationObjective {
 public:
  PlanarLength(const ob::SpaceInformationPtr& si, const Point2& goal, const double radius)
      : ob::PathLengthOptimizationObjective(si), goal_(goal), radius_(radius) {}
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const Pose2 a = poseOf(s1), b = poseOf(s2);
    return ob::Cost(planarDistance(a, b));
  }
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override {
    return std::make_shared<GoalRegionInformedSampler>(pdef, max_calls, goal_, radius_);
  }

 private:
  Point2 goal_;
  double radius_;
};

}  // namespace

Pose2 poseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return Pose2{s->getX(), s->getY(), s->getYaw()};
}

ob::SpaceInformationPtr omplSpaceInformation(const std::shared_ptr<const MotionChecker>& checker) {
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
  return si;
}

ob::ProblemDefinitionPtr omplProblemDefinition(const ob::SpaceInformationPtr& si,
                                               const PlanningProblem& problem,
                                               const PlannerParams& params,
                                               const double cost_target) {
  ob::ScopedState<ob::SE2StateSpace> start(si->getStateSpace());
  start->setXY(problem.start.x, problem.start.y);
  start->setYaw(problem.start.yaw);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<GoalDisk>(si, problem.goal, params.goal_tolerance));
  auto objective = std::make_shared<PlanarLength>(si, problem.goal, params.goal_tolerance);
  // Without a target the threshold stays OMPL's 0: never satisfied, the budget alone stops.
  if (std::isfinite(cost_target)) objective->setCostThreshold(ob::Cost(cost_target));
  pdef->setOptimizationObjective(objective);
  return pdef;
}

long motionChecks(const ob::SpaceInformation& si) {
  return static_cast<const CheckerMotionValidator&>(*si.getMotionValidator()).calls();
}

}  // namespace rrt_replanner::experiment
