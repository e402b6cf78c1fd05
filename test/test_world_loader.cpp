// The world loader: round trips of the shipped worlds, and one test per bad input
// (doc/design.md, "World file"):
// each error names the file, the line and the field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

// A valid world, one field per line so that errors have distinct lines.
std::string validWorld() {
  return "format: 1\n"                             // 1
         "name: test\n"                            // 2
         "arena:\n"                                // 3
         "  size: [10.0, 8.0]\n"                   // 4
         "  wall_thickness: 0.5\n"                 // 5
         "  wall_height: 1.0\n"                    // 6
         "robot:\n"                                // 7
         "  urdf: husky.urdf\n"                    // 8
         "  start: [-3.0, 0.0, 0.0]\n"             // 9
         "  goal: [3.0, 0.0, 0.0]\n"               // 10
         "blocks:\n"                               // 11
         "  - name: b1\n"                          // 12
         "    center: [0.0, 2.0]\n"                // 13
         "    size: [1.0, 2.0]\n"                  // 14
         "    height: 1.0\n"                       // 15
         "moving_obstacles:\n"                     // 16
         "  - name: m1\n"                          // 17
         "    urdf: husky.urdf\n"                  // 18
         "    path: [[0.0, -2.0], [2.0, -2.0]]\n"  // 19
         "    mode: patrol\n"                      // 20
         "    speed: 0.5\n"                        // 21
         "    drive: kinematic\n";                 // 22
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Parses `text` and expects a WorldFileError at `line` naming `field` and saying `what`.
void expectError(const std::string& text, int line, const std::string& field,
                 const std::string& what) {
  try {
    parseWorld(text, "bad.yaml");
    FAIL() << "no error for field " << field;
  } catch (const WorldFileError& error) {
    EXPECT_EQ(error.file(), "bad.yaml");
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_EQ(error.field(), field) << error.what();
    const std::string message = error.what();
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    EXPECT_EQ(message.rfind("bad.yaml:" + std::to_string(line) + ": " + field + ": ", 0), 0u)
        << message;
  }
}

// validWorld() with two robots instead of its one (lines 7 to 17).
std::string twoRobots() {
  const std::string text = validWorld();
  return text.substr(0, text.find("robot:")) +
         "robots:\n"                       // 7
         "  - name: first\n"               // 8
         "    namespace: fleet/first\n"    // 9
         "    urdf: husky.urdf\n"          // 10
         "    start: [-3.0, 0.0, 0.0]\n"   // 11
         "    goal: [3.0, 0.0, 0.0]\n"     // 12
         "  - name: second\n"              // 13
         "    namespace: second\n"         // 14
         "    urdf: husky.urdf\n"          // 15
         "    start: [3.0, 2.0, 3.14]\n"   // 16
         "    goal: [-3.0, 2.0, 0.0]\n" +  // 17
         text.substr(text.find("blocks:"));
}

}  // namespace

TEST(WorldLoader, ValidWorldParses) {
  const World world = parseWorld(validWorld(), "ok.yaml");
  EXPECT_EQ(world.name, "test");
  EXPECT_DOUBLE_EQ(world.arena.size_x, 10.0);
  ASSERT_EQ(world.blocks.size(), 1u);
  EXPECT_DOUBLE_EQ(world.blocks[0].center.y, 2.0);
  EXPECT_DOUBLE_EQ(world.blocks[0].center.yaw, 0.0);
  ASSERT_EQ(world.moving_obstacles.size(), 1u);
  EXPECT_EQ(world.moving_obstacles[0].mode, PathMode::kPatrol);
  EXPECT_EQ(world.moving_obstacles[0].drive, DriveMode::kKinematic);
  ASSERT_TRUE(world.moving_obstacles[0].trajectory);
  EXPECT_NEAR(world.moving_obstacles[0].trajectory->period(), 8.0, 1e-12);
  EXPECT_EQ(world.walls().size(), 4u);
}

TEST(WorldLoader, ShippedReportWorldRoundTrip) {
  const World world = loadWorld(kWorlds + "report.yaml");
  EXPECT_EQ(world.name, "report");
  EXPECT_DOUBLE_EQ(world.arena.size_x, 30.0);
  EXPECT_DOUBLE_EQ(world.arena.size_y, 30.0);
  EXPECT_DOUBLE_EQ(world.arena.wall_thickness, 0.5);
  EXPECT_DOUBLE_EQ(world.arena.wall_height, 1.0);
  EXPECT_DOUBLE_EQ(world.robot().start.x, -12.0);
  EXPECT_DOUBLE_EQ(world.robot().start.y, 12.0);
  EXPECT_DOUBLE_EQ(world.robot().goal.x, 12.0);
  ASSERT_EQ(world.blocks.size(), 7u);
  const double expected[7][4] = {{-6, 10, 2, 6}, {4, 12, 3, 3},  {-4, -4, 4, 2}, {5, 5, 2, 4},
                                 {-10, 0, 3, 3}, {10, -8, 4, 2}, {-3, 7, 2, 2}};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(world.blocks[i].name, "block_" + std::to_string(i + 1));
    EXPECT_DOUBLE_EQ(world.blocks[i].center.x, expected[i][0]);
    EXPECT_DOUBLE_EQ(world.blocks[i].center.y, expected[i][1]);
    EXPECT_DOUBLE_EQ(world.blocks[i].size_x, expected[i][2]);
    EXPECT_DOUBLE_EQ(world.blocks[i].size_y, expected[i][3]);
    EXPECT_DOUBLE_EQ(world.blocks[i].height, 1.0);
  }
  ASSERT_EQ(world.moving_obstacles.size(), 2u);
  EXPECT_EQ(world.moving_obstacles[0].name, "husky_obs_1");
  EXPECT_EQ(world.moving_obstacles[0].mode, PathMode::kLoop);
  EXPECT_DOUBLE_EQ(world.moving_obstacles[0].speed, 0.8);
  EXPECT_EQ(world.moving_obstacles[1].name, "husky_obs_2");
  EXPECT_EQ(world.moving_obstacles[1].mode, PathMode::kPatrol);
  EXPECT_DOUBLE_EQ(world.moving_obstacles[1].speed, 0.5);
}

TEST(WorldLoader, ShippedWorldsAllLoad) {
  for (const char* name :
       {"report_static.yaml", "report_static_diagonal.yaml", "report.yaml", "report_diagonal.yaml",
        "narrow_gap.yaml", "empty_arena.yaml", "maze.yaml", "traffic.yaml"}) {
    SCOPED_TRACE(name);
    const World world = loadWorld(kWorlds + name);
    EXPECT_FALSE(world.name.empty());
    EXPECT_NEAR(world.robot().footprint.length(), 0.9874, 1e-9);
  }
  EXPECT_NEAR(loadWorld(kWorlds + "report_static_diagonal.yaml").robot().start.yaw, 0.785398,
              1e-12);
  EXPECT_DOUBLE_EQ(loadWorld(kWorlds + "report_diagonal.yaml").robot().start.y, -12.0);
  EXPECT_TRUE(loadWorld(kWorlds + "report_static.yaml").moving_obstacles.empty());
}

TEST(WorldLoader, MissingFile) {
  EXPECT_THROW(loadWorld(kWorlds + "does_not_exist.yaml"), WorldFileError);
}
TEST(WorldLoader, YamlSyntaxError) {
  expectError(replaced(validWorld(), "size: [10.0, 8.0]", "size: [10.0, 8.0"), 5, "(yaml)", "");
}
TEST(WorldLoader, EmptyFile) { expectError("", 1, "(file)", "empty"); }
TEST(WorldLoader, UnknownTopLevelKey) {
  expectError(validWorld() + "colour: red\n", 23, "colour", "unknown key");
}
TEST(WorldLoader, UnknownNestedKey) {
  expectError(replaced(validWorld(), "    height: 1.0\n", "    height: 1.0\n    mass: 3\n"), 16,
              "blocks[0].mass", "unknown key");
}
TEST(WorldLoader, DuplicateKey) {
  expectError(replaced(validWorld(), "name: test\n", "name: test\nname: again\n"), 3, "name",
              "duplicate key");
}
TEST(WorldLoader, WrongFormat) {
  expectError(replaced(validWorld(), "format: 1", "format: 2"), 1, "format", "expected 1");
}
TEST(WorldLoader, MissingFormat) {
  expectError(replaced(validWorld(), "format: 1\n", ""), 1, "format", "missing field");
}
TEST(WorldLoader, MissingArenaField) {
  expectError(replaced(validWorld(), "  wall_height: 1.0\n", ""), 4, "arena.wall_height",
              "missing field");
}
TEST(WorldLoader, MissingRobot) {
  const std::string text = validWorld();
  const std::string without =
      text.substr(0, text.find("robot:")) + text.substr(text.find("blocks:"));
  expectError(without, 1, "robot", "missing field");
}
TEST(WorldLoader, WrongTypeNumber) {
  expectError(replaced(validWorld(), "speed: 0.5", "speed: fast"), 21, "moving_obstacles[0].speed",
              "expected a number");
}
TEST(WorldLoader, WrongTypeList) {
  expectError(replaced(validWorld(), "start: [-3.0, 0.0, 0.0]", "start: -3.0"), 9, "robot.start",
              "expected a list of 3 numbers");
}
TEST(WorldLoader, WrongListLength) {
  expectError(replaced(validWorld(), "center: [0.0, 2.0]", "center: [0.0, 2.0, 1.0]"), 13,
              "blocks[0].center", "expected a list of 2 numbers");
}
TEST(WorldLoader, NonFiniteNumber) {
  expectError(replaced(validWorld(), "goal: [3.0, 0.0, 0.0]", "goal: [3.0, .nan, 0.0]"), 10,
              "robot.goal[1]", "must be finite");
}
TEST(WorldLoader, InfiniteNumber) {
  expectError(replaced(validWorld(), "wall_thickness: 0.5", "wall_thickness: .inf"), 5,
              "arena.wall_thickness", "must be finite");
}
TEST(WorldLoader, NegativeSize) {
  expectError(replaced(validWorld(), "size: [1.0, 2.0]", "size: [-1.0, 2.0]"), 14, "blocks[0].size",
              "must be positive");
}
TEST(WorldLoader, ZeroArena) {
  expectError(replaced(validWorld(), "size: [10.0, 8.0]", "size: [0.0, 8.0]"), 4, "arena.size",
              "must be positive");
}
TEST(WorldLoader, NegativeHeight) {
  expectError(replaced(validWorld(), "    height: 1.0", "    height: -1.0"), 15, "blocks[0].height",
              "must be positive");
}
TEST(WorldLoader, StartOutsideArena) {
  expectError(replaced(validWorld(), "start: [-3.0, 0.0, 0.0]", "start: [-30.0, 0.0, 0.0]"), 9,
              "robot.start", "outside the arena");
}
TEST(WorldLoader, GoalOutsideArena) {
  expectError(replaced(validWorld(), "goal: [3.0, 0.0, 0.0]", "goal: [3.0, 4.5, 0.0]"), 10,
              "robot.goal", "outside the arena");
}
TEST(WorldLoader, StartInsideBlock) {
  expectError(replaced(validWorld(), "start: [-3.0, 0.0, 0.0]", "start: [0.2, 2.5, 0.0]"), 9,
              "robot.start", "inside block 'b1'");
}
TEST(WorldLoader, GoalInsideRotatedBlock) {
  // The 1 x 2 block turned by 45 degrees: (-0.6, 2.6) lies on its long axis, outside the unturned
  // box; (0.45, 2.45) lies inside the unturned box but outside the turned one.
  std::string text =
      replaced(validWorld(), "    height: 1.0\n", "    height: 1.0\n    yaw: 0.785398\n");
  expectError(replaced(text, "goal: [3.0, 0.0, 0.0]", "goal: [-0.6, 2.6, 0.0]"), 10, "robot.goal",
              "inside block 'b1'");
  EXPECT_NO_THROW(
      parseWorld(replaced(text, "goal: [3.0, 0.0, 0.0]", "goal: [0.45, 2.45, 0.0]"), "ok"));
}
TEST(WorldLoader, PathWithOnePoint) {
  expectError(replaced(validWorld(), "path: [[0.0, -2.0], [2.0, -2.0]]", "path: [[0.0, -2.0]]"), 19,
              "moving_obstacles[0].path", "at least two points");
}
TEST(WorldLoader, PathWithRepeatedPoint) {
  expectError(replaced(validWorld(), "path: [[0.0, -2.0], [2.0, -2.0]]",
                       "path: [[0.0, -2.0], [0.0, -2.0], [2.0, -2.0]]"),
              19, "moving_obstacles[0].path", "zero-length");
}
TEST(WorldLoader, PathPointOutsideArena) {
  expectError(replaced(validWorld(), "[2.0, -2.0]]", "[20.0, -2.0]]"), 19,
              "moving_obstacles[0].path[1]", "outside the arena");
}
TEST(WorldLoader, BadMode) {
  expectError(replaced(validWorld(), "mode: patrol", "mode: bounce"), 20,
              "moving_obstacles[0].mode", "expected 'loop' or 'patrol'");
}
TEST(WorldLoader, BadDrive) {
  expectError(replaced(validWorld(), "drive: kinematic", "drive: teleport"), 22,
              "moving_obstacles[0].drive", "expected 'kinematic' or 'wheels'");
}
TEST(WorldLoader, ZeroSpeed) {
  expectError(replaced(validWorld(), "speed: 0.5", "speed: 0"), 21, "moving_obstacles[0].speed",
              "must be positive");
}
TEST(WorldLoader, DuplicateName) {
  expectError(replaced(validWorld(), "  - name: m1", "  - name: b1"), 17,
              "moving_obstacles[0].name", "duplicate name 'b1'");
}
TEST(WorldLoader, NameClashesWithWall) {
  expectError(replaced(validWorld(), "  - name: b1", "  - name: wall_north"), 12, "blocks[0].name",
              "duplicate name 'wall_north'");
}
TEST(WorldLoader, BlocksNotAList) {
  const std::string text = validWorld();
  const std::string bad = text.substr(0, text.find("blocks:")) + "blocks: 3\n" +
                          text.substr(text.find("moving_obstacles:"));
  expectError(bad, 11, "blocks", "expected a list");
}
TEST(WorldLoader, MissingUrdfFile) {
  expectError(replaced(validWorld(), "  urdf: husky.urdf\n  start", "  urdf: nope.urdf\n  start"),
              8, "robot.urdf", "cannot open URDF");
}
TEST(WorldLoader, UrdfRelativeToPackageFolder) {
  const World world = parseWorld(validWorld(), "ok.yaml");
  EXPECT_EQ(world.robot().urdf_file, urdfDirectory() + "/husky.urdf");
}

TEST(WorldRobots, ListParsesInOrder) {
  const World world = parseWorld(twoRobots(), "ok.yaml");
  ASSERT_EQ(world.robots.size(), 2u);
  EXPECT_EQ(world.robots[0].name, "first");
  EXPECT_EQ(world.robots[0].ns, "fleet/first");
  EXPECT_EQ(world.robots[1].name, "second");
  EXPECT_EQ(world.robots[1].ns, "second");
  EXPECT_DOUBLE_EQ(world.robots[1].start.yaw, 3.14);
  EXPECT_DOUBLE_EQ(world.robots[1].goal.x, -3.0);
  EXPECT_EQ(&world.robot(), &world.robots[0]);
  EXPECT_NEAR(world.robots[1].footprint.length(), 0.9874, 1e-9);
}
TEST(WorldRobots, SingleRobotIsOneInTheRootNamespace) {
  const World world = loadWorld(kWorlds + "report.yaml");
  ASSERT_EQ(world.robots.size(), 1u);
  EXPECT_EQ(world.robot().name, "robot");
  EXPECT_EQ(world.robot().ns, "");
}
TEST(WorldRobots, ShippedTwoRobotWorldLoads) {
  const World world = loadWorld(kWorlds + "two_robots.yaml");
  ASSERT_EQ(world.robots.size(), 2u);
  EXPECT_EQ(world.robots[0].ns, "husky_1");
  EXPECT_EQ(world.robots[1].ns, "husky_2");
  EXPECT_EQ(world.moving_obstacles.size(), 2u);
}
TEST(WorldRobots, BadEntriesAreOneLineErrors) {
  struct Bad {
    std::string from, to;
    int line;
    std::string field, what;
  };
  const std::string list = "robots:\n" + twoRobots().substr(twoRobots().find("  - name: first"));
  const std::vector<Bad> cases{
      {"blocks:\n", "robot: {urdf: husky.urdf, start: [0, 0, 0], goal: [1, 0, 0]}\nblocks:\n", 18,
       "robot", "either robot or robots"},
      {list.substr(0, list.find("blocks:")), "robots: []\n", 7, "robots", "at least one robot"},
      {list.substr(0, list.find("blocks:")), "robots: 2\n", 7, "robots", "expected a list"},
      {"    namespace: second\n", "", 13, "robots[1].namespace", "missing field"},
      {"    namespace: second\n", "    ns: second\n", 14, "robots[1].ns", "unknown key"},
      {"name: second", "name: first", 13, "robots[1].name", "duplicate name 'first'"},
      {"name: second", "name: b1", 13, "robots[1].name", "duplicate name 'b1'"},
      {"namespace: second", "namespace: fleet/first", 14, "robots[1].namespace",
       "robot 'first' has namespace 'fleet/first' too"},
      // 1.0 m apart: the Huskies' circumradii (0.60 m each) overlap.
      {"start: [3.0, 2.0, 3.14]", "start: [-3.0, 1.0, 3.14]", 16, "robots[1].start",
       "from robot 'first''s start: closer than 1.2"},
      {"goal: [-3.0, 2.0, 0.0]", "goal: [3.5, 0.5, 0.0]", 17, "robots[1].goal",
       "from robot 'first''s goal"},
      {"start: [3.0, 2.0, 3.14]", "start: [0.2, 2.5, 3.14]", 16, "robots[1].start",
       "inside block 'b1'"},
      {"goal: [-3.0, 2.0, 0.0]", "goal: [-3.0, 9.0, 0.0]", 17, "robots[1].goal",
       "outside the arena"}};
  for (const Bad& bad : cases) {
    SCOPED_TRACE(bad.to);
    expectError(replaced(twoRobots(), bad.from, bad.to), bad.line, bad.field, bad.what);
  }
  for (const std::string ns : {"/second", "second/", "2nd", "a//b", "se cond", "fleet/_x"}) {
    expectError(replaced(twoRobots(), "namespace: second", "namespace: \"" + ns + "\""), 14,
                "robots[1].namespace", "relative ROS name");
  }
}
