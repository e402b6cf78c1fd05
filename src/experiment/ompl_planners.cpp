#include "ompl_planners.h"

#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <functional>
#include <map>
#include <stdexcept>

#include "arguments.h"
#include "ompl_bridge.h"

namespace rrt_replanner::experiment {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// The planners that steer get range = step_length (the longest edge, as ours), those with a goal
// bias get goal_bias. RRTstar and InformedRRTstar rewire within a radius rather than over their
// k nearest, as our rrt_star and informed_rrt_star do (measured on report_static.yaml, k-nearest
// InformedRRTstar reached 1.10x the optimum on none of 5 seeds within 1 s, the radius variant on
// all); OMPL caps that radius at the range. Every other parameter is OMPL's default: the rewire
// factor 1.1, BIT*'s and AIT*'s batches of 100 samples, their pruning, ABIT*'s inflation and
// truncation schedules, InformedRRTstar's pruning.
template <class RrtPlanner>
ob::PlannerPtr steering(const ob::SpaceInformationPtr& si, const PlannerParams& params) {
  auto planner = std::make_shared<RrtPlanner>(si);
  planner->setRange(params.step_length);
  planner->setGoalBias(params.goal_bias);
  return planner;
}

template <class RrtStar>
ob::PlannerPtr withinRadius(const ob::SpaceInformationPtr& si, const PlannerParams& params) {
  const ob::PlannerPtr planner = steering<RrtStar>(si, params);
  planner->as<RrtStar>()->setKNearest(false);
  return planner;
}

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, const PlannerParams&)>;

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> table{
      {"RRT", steering<og::RRT>},
      {"RRTstar", withinRadius<og::RRTstar>},
      {"InformedRRTstar", withinRadius<og::InformedRRTstar>},
      {"BITstar",
       [](const ob::SpaceInformationPtr& si, const PlannerParams&) -> ob::PlannerPtr {
         return std::make_shared<og::BITstar>(si);
       }},
      {"ABITstar",
       [](const ob::SpaceInformationPtr& si, const PlannerParams&) -> ob::PlannerPtr {
         return std::make_shared<og::ABITstar>(si);
       }},
      {"AITstar",
       [](const ob::SpaceInformationPtr& si, const PlannerParams&) -> ob::PlannerPtr {
         return std::make_shared<og::AITstar>(si);
       }},
      {"RRTConnect",
       [](const ob::SpaceInformationPtr& si, const PlannerParams& params) -> ob::PlannerPtr {
         auto planner = std::make_shared<og::RRTConnect>(si);
         planner->setRange(params.step_length);
         return planner;
       }},
      {"RRTsharp", steering<og::RRTsharp>},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& omplPlannerNames() {
  static const std::vector<std::string> names{"RRT",      "RRTstar", "InformedRRTstar", "BITstar",
                                              "ABITstar", "AITstar", "RRTConnect",      "RRTsharp"};
  return names;
}

void checkOmplPlannerNames(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (factories().count(name) == 0) {
      std::string known;
      for (const std::string& n : omplPlannerNames()) known += (known.empty() ? "" : ", ") + n;
      throw UsageError("unknown OMPL planner '" + name + "' (known: " + known + ")");
    }
  }
}

ob::PlannerPtr makeOmplPlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                               const PlannerParams& params) {
  const auto found = factories().find(name);
  if (found == factories().end())
    throw std::invalid_argument("unknown OMPL planner '" + name + "'");
  return found->second(si, params);
}

}  // namespace rrt_replanner::experiment
