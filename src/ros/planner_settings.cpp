#include "planner_settings.h"

#include <vector>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "node_params.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner {
namespace {

void requirePositive(const double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("~") + name + " must be a positive number");
  }
}

// The file the node loads, wherever its reader runs (a replay, in another folder).
std::string absoluteFile(const std::string& file) {
  return file.empty() ? file : std::filesystem::absolute(file).lexically_normal().string();
}

template <typename Enum>
Enum choiceParam(const ros::NodeHandle& pnh, const std::string& name,
                 const std::vector<std::pair<std::string, Enum>>& choices) {
  const std::string value = param(pnh, name, choices.front().first);
  std::string expected;
  for (const auto& [word, choice] : choices) {
    if (word == value) return choice;
    expected += (expected.empty() ? "" : ", ") + word;
  }
  throw std::invalid_argument("~" + name + " must be one of " + expected + ", not '" + value + "'");
}

// ~world, ~map_source, ~map_file, ~unknown_cells and ~urdf; a world file is required unless the
// map comes from elsewhere.
void readMapSettings(const ros::NodeHandle& pnh, PlannerSettings& s) {
  s.map_source = choiceParam<MapSource>(
      pnh, "map_source",
      {{"world", MapSource::kWorld}, {"file", MapSource::kFile}, {"topic", MapSource::kTopic}});
  const bool has_world = pnh.getParam("world", s.world);
  if (!has_world && s.map_source == MapSource::kWorld) {
    throw std::invalid_argument(
        "nothing gives a static map: set ~world (a world file), or ~map_source to file (with "
        "~map_file) or topic (a nav_msgs/OccupancyGrid on map)");
  }
  s.world = absoluteFile(s.world);
  if (s.map_source == MapSource::kFile && !pnh.getParam("map_file", s.map_file)) {
    throw std::invalid_argument("~map_source file needs ~map_file (a map_server YAML file)");
  }
  s.map_file = absoluteFile(s.map_file);
  s.unknown_cells = choiceParam<UnknownCells>(
      pnh, "unknown_cells", {{"occupied", UnknownCells::kOccupied}, {"free", UnknownCells::kFree}});
  s.urdf = absoluteFile(param(pnh, "urdf", urdfDirectory() + "/husky.urdf"));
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
  if (use_world_goal && world.empty()) throw std::invalid_argument("~use_world_goal needs ~world");
  if (!std::isfinite(planner_patience) || planner_patience < 0.0)
    throw std::invalid_argument("~planner_patience must be a finite number of seconds >= 0");
}

PlannerSettings readPlannerSettings(const ros::NodeHandle& pnh) {
  PlannerSettings s;
  readMapSettings(pnh, s);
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
  s.planner_patience = param(pnh, "planner_patience", s.planner_patience);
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
  msg.robot = s.robot;
  msg.planner_patience = s.planner_patience;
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
  s.robot = msg.robot;
  s.planner_patience = msg.planner_patience;
  s.validate();
  return s;
}

}  // namespace rrt_replanner
