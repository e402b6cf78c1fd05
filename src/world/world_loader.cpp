#include "rrt_replanner/world/world_loader.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <tuple>

#include "field_reader.h"
#include "rrt_replanner/world/one_line.h"
#include "rrt_replanner/world/package_share.h"
#include "rrt_replanner/world/urdf_footprint.h"
#include "world_map.h"

namespace rrt_replanner {
namespace {

std::string lineText(const std::string& file, const int line, const std::string& field,
                     const std::string& what) {
  std::ostringstream text;
  text << oneLine(file) << ":" << line << ": " << oneLine(field) << ": " << oneLine(what);
  return text.str();
}

std::string resolveUrdf(const std::string& name) {
  if (!name.empty() && name.front() == '/') return name;
  return urdfDirectory() + "/" + name;
}

Footprint readFootprint(const FieldReader& reader, const YAML::Node& node, const std::string& field,
                        std::string& resolved) {
  resolved = resolveUrdf(reader.text(node, field));
  try {
    return footprintFromUrdf(resolved);
  } catch (const std::runtime_error& error) {
    reader.fail(node, field, error.what());
  }
}

Pose2 readPose(const FieldReader& reader, const YAML::Node& node, const std::string& field) {
  const std::vector<double> v = reader.numbers(node, field, 3);
  return Pose2{v[0], v[1], v[2]};
}

Arena readArena(const FieldReader& reader, const YAML::Node& node) {
  reader.expectMap(node, "arena", {"size", "wall_thickness", "wall_height"});
  Arena arena;
  const YAML::Node size = reader.require(node, "size", "arena");
  const std::vector<double> sizes = reader.numbers(size, "arena.size", 2);
  if (!(sizes[0] > 0.0 && sizes[1] > 0.0)) reader.fail(size, "arena.size", "must be positive");
  arena.size_x = sizes[0];
  arena.size_y = sizes[1];
  arena.wall_thickness =
      reader.positive(reader.require(node, "wall_thickness", "arena"), "arena.wall_thickness");
  arena.wall_height =
      reader.positive(reader.require(node, "wall_height", "arena"), "arena.wall_height");
  return arena;
}

OrientedBox readBlock(const FieldReader& reader, const YAML::Node& node, const std::string& field) {
  reader.expectMap(node, field, {"name", "center", "size", "height", "yaw"});
  OrientedBox block;
  block.name = reader.text(reader.require(node, "name", field), field + ".name");
  const YAML::Node center = reader.require(node, "center", field);
  const std::vector<double> c = reader.numbers(center, field + ".center", 2);
  const YAML::Node size = reader.require(node, "size", field);
  const std::vector<double> s = reader.numbers(size, field + ".size", 2);
  if (!(s[0] > 0.0 && s[1] > 0.0)) reader.fail(size, field + ".size", "must be positive");
  const double yaw = node["yaw"] ? reader.number(node["yaw"], field + ".yaw") : 0.0;
  block.center = Pose2{c[0], c[1], yaw};
  block.size_x = s[0];
  block.size_y = s[1];
  block.height = reader.positive(reader.require(node, "height", field), field + ".height");
  return block;
}

void checkFreePoint(const FieldReader& reader, const World& world, const YAML::Node& node,
                    const std::string& field, const Pose2& pose) {
  if (!world.arena.contains(Point2{pose.x, pose.y})) {
    reader.fail(node, field, "is outside the arena");
  }
  for (const OrientedBox& block : world.blocks) {
    if (block.contains(Point2{pose.x, pose.y})) {
      reader.fail(node, field, "is inside block '" + block.name + "'");
    }
  }
}

MovingObstacle readMovingObstacle(const FieldReader& reader, const World& world,
                                  const YAML::Node& node, const std::string& field) {
  reader.expectMap(node, field, {"name", "urdf", "path", "mode", "speed", "drive"});
  MovingObstacle obstacle;
  obstacle.name = reader.text(reader.require(node, "name", field), field + ".name");
  obstacle.footprint = readFootprint(reader, reader.require(node, "urdf", field), field + ".urdf",
                                     obstacle.urdf_file);

  const YAML::Node path = reader.require(node, "path", field);
  if (!path.IsSequence()) reader.fail(path, field + ".path", "expected a list of [x, y] points");
  if (path.size() < 2) reader.fail(path, field + ".path", "needs at least two points");
  for (size_t i = 0; i < path.size(); ++i) {
    const std::string point_field = field + ".path[" + std::to_string(i) + "]";
    const std::vector<double> p = reader.numbers(path[i], point_field, 2);
    if (!world.arena.contains(Point2{p[0], p[1]})) {
      reader.fail(path[i], point_field, "is outside the arena");
    }
    obstacle.path.push_back(Point2{p[0], p[1]});
  }

  obstacle.mode = readChoice<PathMode>(reader, reader.require(node, "mode", field), field + ".mode",
                                       {{"loop", PathMode::kLoop}, {"patrol", PathMode::kPatrol}});

  const YAML::Node speed = reader.require(node, "speed", field);
  obstacle.speed = reader.positive(speed, field + ".speed");

  obstacle.drive =
      readChoice<DriveMode>(reader, reader.require(node, "drive", field), field + ".drive",
                            {{"kinematic", DriveMode::kKinematic}, {"wheels", DriveMode::kWheels}});

  try {
    obstacle.trajectory =
        std::make_shared<const PathTrajectory>(obstacle.path, obstacle.mode, obstacle.speed);
  } catch (const std::invalid_argument& error) {
    reader.fail(path, field + ".path", error.what());
  }
  return obstacle;
}

// The list `key` of the root (none: empty), each element read by read(node, field). Walls,
// blocks and moving obstacles share one namespace, `names`, which each element's name joins.
template <typename Element, typename ReadElement>
std::vector<Element> readNamedList(const FieldReader& reader, const YAML::Node& root,
                                   const std::string& key, std::set<std::string>& names,
                                   const ReadElement& read) {
  std::vector<Element> out;
  const YAML::Node list = root[key];
  if (!list) return out;
  if (!list.IsSequence()) reader.fail(list, key, "expected a list");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string field = key + "[" + std::to_string(i) + "]";
    out.push_back(read(list[i], field));
    if (!names.insert(out.back().name).second) {
      reader.fail(list[i]["name"], field + ".name", "duplicate name '" + out.back().name + "'");
    }
  }
  return out;
}

// A robot's urdf, start and goal in `node`; start and goal must be free of the world's arena walls
// and blocks.
RobotSpec readRobotBody(const FieldReader& reader, const YAML::Node& node, const std::string& field,
                        const World& world) {
  RobotSpec spec;
  spec.footprint =
      readFootprint(reader, reader.require(node, "urdf", field), field + ".urdf", spec.urdf_file);
  const YAML::Node start = reader.require(node, "start", field);
  spec.start = readPose(reader, start, field + ".start");
  checkFreePoint(reader, world, start, field + ".start", spec.start);
  const YAML::Node goal = reader.require(node, "goal", field);
  spec.goal = readPose(reader, goal, field + ".goal");
  checkFreePoint(reader, world, goal, field + ".goal", spec.goal);
  return spec;
}

// `robot:`, the single robot, in the root namespace.
RobotSpec readRobot(const FieldReader& reader, const YAML::Node& robot, const World& world) {
  reader.expectMap(robot, "robot", {"urdf", "start", "goal"});
  RobotSpec spec = readRobotBody(reader, robot, "robot", world);
  spec.name = "robot";
  return spec;
}

// A relative ROS name: parts of letters, digits and '_', each starting with a letter, joined by
// '/' (sim_node resolves it in its own namespace, as a <group ns> does).
bool isRelativeRosName(const std::string& name) {
  bool part_start = true;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '/' && !part_start) {
      part_start = true;
    } else if (part_start ? std::isalpha(u) : (std::isalnum(u) || c == '_')) {
      part_start = false;
    } else {
      return false;
    }
  }
  return !part_start;
}

// One entry of `robots:`.
RobotSpec readListedRobot(const FieldReader& reader, const YAML::Node& node,
                          const std::string& field, const World& world) {
  reader.expectMap(node, field, {"name", "namespace", "urdf", "start", "goal"});
  const std::string name = reader.text(reader.require(node, "name", field), field + ".name");
  const YAML::Node ns = reader.require(node, "namespace", field);
  const std::string ns_text = reader.text(ns, field + ".namespace");
  if (!isRelativeRosName(ns_text)) {
    reader.fail(ns, field + ".namespace",
                "expected a relative ROS name such as 'husky_1', got '" + ns_text + "'");
  }
  RobotSpec spec = readRobotBody(reader, node, field, world);
  spec.name = name;
  spec.ns = ns_text;
  return spec;
}

// Two robots closer than the sum of their footprints' circumradii can touch as soon as one of
// them turns in place: robot `i` must start and end that far from every robot before it.
void checkRobotsApart(const FieldReader& reader, const YAML::Node& list,
                      const std::vector<RobotSpec>& robots, const size_t i) {
  const RobotSpec& robot = robots[i];
  const std::string field = "robots[" + std::to_string(i) + "]";
  for (size_t j = 0; j < i; ++j) {
    const RobotSpec& other = robots[j];
    if (other.ns == robot.ns) {
      reader.fail(list[i]["namespace"], field + ".namespace",
                  "robot '" + other.name + "' has namespace '" + robot.ns + "' too");
    }
    const double apart = robot.footprint.circumradius() + other.footprint.circumradius();
    for (const auto& [key, mine, theirs] : {std::make_tuple("start", robot.start, other.start),
                                            std::make_tuple("goal", robot.goal, other.goal)}) {
      const double distance = planarDistance(mine, theirs);
      if (distance >= apart) continue;
      std::ostringstream what;
      what.precision(3);
      what << "is " << distance << " m from robot '" << other.name << "''s " << key
           << ": closer than " << apart << " m, where one turning in place can touch the other";
      reader.fail(list[i][key], field + "." + key, what.str());
    }
  }
}

// `robot:` or `robots:` (a non-empty list), exactly one of them. Robots of a list join the
// world's names.
std::vector<RobotSpec> readRobots(const FieldReader& reader, const YAML::Node& root,
                                  std::set<std::string>& names, const World& world) {
  const YAML::Node list = root["robots"];
  if (!list) return {readRobot(reader, reader.require(root, "robot", ""), world)};
  if (root["robot"]) reader.fail(root["robot"], "robot", "give either robot or robots, not both");
  if (list.IsSequence() && list.size() == 0)
    reader.fail(list, "robots", "needs at least one robot");
  const std::vector<RobotSpec> robots = readNamedList<RobotSpec>(
      reader, root, "robots", names, [&](const YAML::Node& node, const std::string& field) {
        return readListedRobot(reader, node, field, world);
      });
  for (size_t i = 0; i < robots.size(); ++i) checkRobotsApart(reader, list, robots, i);
  return robots;
}

// The arena and the blocks, or a map's extent and occupied cells (world_map.h); their names
// join `names`.
void readStaticWorld(const FieldReader& reader, const YAML::Node& root, World& world,
                     std::set<std::string>& names) {
  if (root["map"]) {
    const char* other = root["arena"] ? "arena" : root["blocks"] ? "blocks" : nullptr;
    if (other != nullptr) {
      reader.fail(root[other], other, "cannot be given with 'map' (the map is the static world)");
    }
    world = withStaticMap(std::move(world), readWorldMap(reader, root["map"]));
    for (const OrientedBox& wall : world.walls()) names.insert(wall.name);
    for (const OrientedBox& box : world.blocks) names.insert(box.name);
    return;
  }
  world.arena = readArena(reader, reader.require(root, "arena", ""));
  for (const OrientedBox& wall : world.walls()) names.insert(wall.name);
  world.blocks = readNamedList<OrientedBox>(reader, root, "blocks", names,
                                            [&](const YAML::Node& node, const std::string& field) {
                                              return readBlock(reader, node, field);
                                            });
}

}  // namespace

WorldFileError::WorldFileError(const std::string& file, const int line, const std::string& field,
                               const std::string& what)
    : std::runtime_error(lineText(file, line, field, what)),
      file_(file),
      line_(line),
      field_(field) {}

std::string urdfDirectory() {
  const char* override_dir = std::getenv("RRT_REPLANNER_URDF_DIR");
  if (override_dir != nullptr && override_dir[0] != '\0') return override_dir;
  return packageShareDirectory() + "/urdf";
}

World parseWorld(const std::string& yaml_text, const std::string& file) {
  const FieldReader reader(file);
  const YAML::Node root = loadYaml(yaml_text, file);
  reader.expectMap(
      root, "",
      {"format", "name", "arena", "robot", "robots", "blocks", "map", "moving_obstacles"});

  const YAML::Node format = reader.require(root, "format", "");
  if (!format.IsScalar() || format.Scalar() != "1") {
    reader.fail(format, "format", "expected 1, got '" + format.Scalar() + "'");
  }

  World world;
  world.source_file = file;
  world.name = reader.text(reader.require(root, "name", ""), "name");
  std::set<std::string> names;
  readStaticWorld(reader, root, world, names);
  world.robots = readRobots(reader, root, names, world);
  world.moving_obstacles =
      readNamedList<MovingObstacle>(reader, root, "moving_obstacles", names,
                                    [&](const YAML::Node& node, const std::string& field) {
                                      return readMovingObstacle(reader, world, node, field);
                                    });
  return world;
}

World loadWorld(const std::string& file) { return parseWorld(readTextFile(file), file); }

}  // namespace rrt_replanner
