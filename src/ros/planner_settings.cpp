#include "planner_settings.h"

#include <vector>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "node_params.h"

namespace rrt_replanner {
namespace {

void requirePositive(const double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("~") + name + " must be a positive number");
  }
}

}  // namespace

void PlannerSettings::validate() const {
  const SupervisorParams& p = supervisor;
  if (p.iterations < 1) throw std::invalid_argument("~iterations must be positive");
  requirePositive(p.horizon, "horizon");
  requirePositive(p.follower.max_linear, "max_linear");
  requirePositive(p.follower.max_angular, "max_angular");
  if (!(p.checker.margin >= 0.0) || !std::isfinite(p.checker.margin)) {
    throw std::invalid_argument("~margin must be a non-negative number");
  }
  requirePositive(control_rate, "control_rate");
}

PlannerSettings readPlannerSettings(const ros::NodeHandle& pnh) {
  PlannerSettings s;
  if (!pnh.getParam("world", s.world)) {
    throw std::invalid_argument("parameter ~world (a world file, for the static map) is required");
  }
  // The file the node loads, wherever its reader runs (a replay, in another folder).
  if (!s.world.empty()) s.world = std::filesystem::absolute(s.world).lexically_normal().string();
  SupervisorParams& p = s.supervisor;
  p.algorithm = param(pnh, "algorithm", p.algorithm);
  p.iterations = param(pnh, "iterations", static_cast<int>(p.iterations));
  p.planning.step_length = param(pnh, "step_length", p.planning.step_length);
  p.planning.search_radius = param(pnh, "search_radius", p.planning.search_radius);
  p.goal_tolerance = param(pnh, "goal_tolerance", p.goal_tolerance);
  p.checker.margin = param(pnh, "margin", p.checker.margin);
  p.horizon = param(pnh, "horizon", p.horizon);
  p.follower.max_linear = param(pnh, "max_linear", p.follower.max_linear);
  p.follower.max_angular = param(pnh, "max_angular", p.follower.max_angular);
  const int seed = param(pnh, "seed", 0);
  if (seed < 0) throw std::invalid_argument("~seed must be non-negative");
  s.seed = static_cast<unsigned long>(seed);
  s.control_rate = param(pnh, "control_rate", s.control_rate);
  s.use_world_goal = param(pnh, "use_world_goal", s.use_world_goal);
  s.lockstep = param(pnh, "lockstep", s.lockstep);
  s.robot = param(pnh, "robot", s.robot);
  s.validate();
  return s;
}

std::size_t robotIndex(const World& world, const PlannerSettings& settings,
                       const std::string& node_namespace) {
  const std::vector<RobotSpec>& robots = world.robots;
  std::string known;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (!settings.robot.empty() && robots[i].name == settings.robot) return i;
    const std::string suffix = "/" + robots[i].ns;
    const bool in_namespace =
        node_namespace.size() >= suffix.size() &&
        node_namespace.compare(node_namespace.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (settings.robot.empty() && robots.size() > 1 && in_namespace) return i;
    known += (known.empty() ? "'" : ", '") + robots[i].name + "' in '" + robots[i].ns + "'";
  }
  if (settings.robot.empty() && robots.size() == 1) return 0;
  throw std::invalid_argument(
      (settings.robot.empty() ? "no robot of the world runs in namespace '" + node_namespace + "'"
                              : "no robot '" + settings.robot + "' in the world") +
      " (robots " + known + "): set ~robot");
}

rrt_replanner::PlannerConfig toConfigMsg(const PlannerSettings& s) {
  rrt_replanner::PlannerConfig msg;
  const SupervisorParams& p = s.supervisor;
  msg.world = s.world;
  msg.algorithm = p.algorithm;
  msg.iterations = p.iterations;
  msg.step_length = p.planning.step_length;
  msg.search_radius = p.planning.search_radius;
  msg.goal_tolerance = p.goal_tolerance;
  msg.margin = p.checker.margin;
  msg.horizon = p.horizon;
  msg.max_linear = p.follower.max_linear;
  msg.max_angular = p.follower.max_angular;
  msg.seed = s.seed;
  msg.control_rate = s.control_rate;
  msg.use_world_goal = s.use_world_goal;
  msg.lockstep = s.lockstep;
  return msg;
}

PlannerSettings fromConfigMsg(const rrt_replanner::PlannerConfig& msg) {
  PlannerSettings s;
  SupervisorParams& p = s.supervisor;
  s.world = msg.world;
  p.algorithm = msg.algorithm;
  p.iterations = msg.iterations;
  p.planning.step_length = msg.step_length;
  p.planning.search_radius = msg.search_radius;
  p.goal_tolerance = msg.goal_tolerance;
  p.checker.margin = msg.margin;
  p.horizon = msg.horizon;
  p.follower.max_linear = msg.max_linear;
  p.follower.max_angular = msg.max_angular;
  s.seed = msg.seed;
  s.control_rate = msg.control_rate;
  s.use_world_goal = msg.use_world_goal;
  s.lockstep = msg.lockstep;
  s.validate();
  return s;
}

}  // namespace rrt_replanner
