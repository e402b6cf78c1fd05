// Inputs the loader fuzz test (test_loader_fuzz.cpp) found mishandled, each kept as a case.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rrt_replanner/world/path_trajectory.h"
#include "rrt_replanner/world/urdf_footprint.h"
#include "rrt_replanner/world/urdf_robot.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

const std::string kSourceDir = RRT_REPLANNER_SOURCE_DIR;

std::string readFile(const std::string& path) {
  std::ifstream stream(path);
  std::stringstream text;
  text << stream.rdbuf();
  return text.str();
}

std::string repeated(const std::string& piece, const size_t count) {
  std::string text;
  for (size_t i = 0; i < count; ++i) text += piece;
  return text;
}

// The Husky's URDF with `markup` inserted before its first link.
std::string huskyWith(const std::string& markup) {
  std::string text = readFile(kSourceDir + "/urdf/husky.urdf");
  text.insert(text.find("<link"), markup);
  return text;
}

// The message footprintFromUrdf throws for `file`, or "no error".
std::string footprintOrError(const std::string& file) {
  try {
    footprintFromUrdf(file);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

// TinyXML recursed once per level and overflowed the stack.
TEST(LoaderRegressions, UrdfNestedTooDeepIsRejected) {
  const std::string text = huskyWith(repeated("<a>", 100000));
  try {
    parseUrdfRobot(text, "deep.urdf");
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "URDF 'deep.urdf' nests elements more than 100 deep");
  }
}

TEST(LoaderRegressions, UrdfNestingWithinTheLimitLoads) {
  // 60 levels of an element urdfdom ignores, plus comments, CDATA and quoted '>' that must not
  // count as levels.
  const std::string markup =
      repeated("<a x=\"/>\">", 60) + "<!-- <b><b> --><![CDATA[<c>]]>" + repeated("</a>", 60);
  EXPECT_NO_THROW(footprintOf(parseUrdfRobot(huskyWith(markup), "ok.urdf")));
}

// Keys, values and YAML parser messages quoted in an error put their line breaks in it.
TEST(LoaderRegressions, WorldErrorsEscapeLineBreaks) {
  const std::string world = readFile(kSourceDir + "/worlds/empty_arena.yaml");
  const auto message = [](const std::string& text) -> std::string {
    try {
      parseWorld(text, "bad.yaml");
    } catch (const WorldFileError& error) {
      return error.what();
    }
    return "no error";
  };
  std::string key = world;
  key.insert(key.find("name:"), "\"na\\nme\": 1\n");
  EXPECT_EQ(message(key), "bad.yaml:4: na\\nme: unknown key");
  std::string format = world;
  format.replace(format.find("format: 1"), 9, "format: \"two\\nlines\"");
  EXPECT_EQ(message(format), "bad.yaml:3: format: expected 1, got 'two\\nlines'");
  EXPECT_EQ(message("format: 1\nname: \"a\\\rb\"\n"),
            "bad.yaml:2: (yaml): unknown escape character: \\r");
}

// A positive but tiny speed gave an obstacle an infinite period, whose pose(t) is meaningless.
TEST(LoaderRegressions, ObstacleSpeedTooSmallForItsPath) {
  std::string world = readFile(kSourceDir + "/worlds/short_crossing.yaml");
  world.replace(world.find("speed: 0.6"), 10, "speed: 1e-320");
  try {
    parseWorld(world, "slow.yaml");
    FAIL() << "no error";
  } catch (const WorldFileError& error) {
    EXPECT_EQ(error.field(), "moving_obstacles[0].path");
    EXPECT_NE(std::string(error.what()).find("takes an infinite time at this speed"),
              std::string::npos)
        << error.what();
  }
}

TEST(LoaderRegressions, TrajectorySegmentsMustTakeFiniteNonZeroTime) {
  EXPECT_THROW(PathTrajectory({{0.0, 0.0}, {1e-300, 0.0}}, PathMode::kPatrol, 1e308),
               std::invalid_argument);
  EXPECT_THROW(PathTrajectory({{-1e308, 0.0}, {1e308, 0.0}}, PathMode::kPatrol, 1.0),
               std::invalid_argument);
  EXPECT_NO_THROW(PathTrajectory({{0.0, 0.0}, {1e-300, 0.0}}, PathMode::kPatrol, 1e-10));
}

// Finite numbers whose sums overflow: two joint origins of 1e308 put a link at infinity, and the
// footprint's bounds silently ignored the NaN corners that followed.
TEST(LoaderRegressions, UrdfGeometryThatOverflowsIsRejected) {
  const std::string chained = R"(<robot name="r">
  <link name="base_link"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <link name="a"/>
  <link name="b"><collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="ja" type="fixed"><parent link="base_link"/><child link="a"/>
    <origin xyz="1e308 0 0"/></joint>
  <joint name="jb" type="fixed"><parent link="a"/><child link="b"/>
    <origin xyz="1e308 0 0"/></joint>
</robot>)";
  try {
    parseUrdfRobot(chained, "far.urdf");
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(),
                 "URDF 'far.urdf': link 'b' has a non-finite pose (from its joint origins)");
  }
  const std::string huge = R"(<robot name="r"><link name="base_link">
  <collision><origin xyz="1.7e308 0 0"/><geometry><box size="1e308 1 1"/></geometry></collision>
  </link></robot>)";
  EXPECT_THROW(footprintOf(parseUrdfRobot(huge, "huge.urdf")), std::runtime_error);
  const std::string flat = R"(<robot name="r"><link name="base_link">
  <collision><geometry><box size="0 0 1"/></geometry></collision></link></robot>)";
  EXPECT_THROW(footprintOf(parseUrdfRobot(flat, "flat.urdf")), std::runtime_error);
}

// urdfdom skipped an element it could not read, and the rest of its link, and loaded the robot: a
// Husky without its front left wheel's collision, or without its chassis's mass and collision.
TEST(LoaderRegressions, UrdfElementsUrdfdomSkipsAreErrors) {
  const std::string husky = readFile(kSourceDir + "/urdf/husky.urdf");
  const auto message = [](const std::string& text) -> std::string {
    try {
      parseUrdfRobot(text, "skip.urdf");
    } catch (const std::runtime_error& error) {
      return error.what();
    }
    return "no error";
  };
  const std::string wheel =
      "<cylinder radius=\"0.1651\" length=\"0.1143\"/></geometry>\n    </collision>";
  std::string no_radius = husky;
  no_radius.replace(no_radius.find(wheel), 26, "<cylinder ");
  const std::string why =
      "' has an element urdfdom cannot read (a missing or non-numeric attribute, or an unknown "
      "shape, in its inertial, visual or collision)";
  EXPECT_EQ(message(no_radius), "URDF 'skip.urdf': link 'front_left_wheel_link" + why);
  std::string no_mass = husky;
  no_mass.replace(no_mass.find("<mass value=\"46.034\"/>"), 22, "<mass value=\"nan\"/>");
  EXPECT_EQ(message(no_mass), "URDF 'skip.urdf': link 'base_link" + why);
}

// yaml-cpp stops deep nesting, with "bad file" for a message.
TEST(LoaderRegressions, WorldNestedTooDeepSaysSo) {
  try {
    parseWorld("format: 1\nname: " + repeated("[", 5000) + "\n", "deep.yaml");
    FAIL() << "no error";
  } catch (const WorldFileError& error) {
    EXPECT_STREQ(error.what(),
                 "deep.yaml:3: (yaml): nested deeper than the YAML parser takes (500 levels)");
  }
}

// urdfdom accepts joints that make a loop. The walk from the root then looped forever (a link
// that is its own parent, or the child of two joints) or gave a link that it never reached an
// uninitialised pose (husky.urdf with base_footprint_joint's parent set to base_footprint).
TEST(LoaderRegressions, UrdfJointsMustMakeATree) {
  const auto message = [](const std::string& text) -> std::string {
    try {
      parseUrdfRobot(text, "loop.urdf");
    } catch (const std::runtime_error& error) {
      return error.what();
    }
    return "no error";
  };
  // base_link, a and b; a joint per "parent>child" pair.
  const auto robot = [](const std::vector<std::string>& joints) {
    std::string text =
        R"(<robot name="r"><link name="base_link"/><link name="a"/><link name="b"/>)";
    for (size_t i = 0; i < joints.size(); ++i) {
      const size_t gt = joints[i].find('>');
      text += "<joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"" +
              joints[i].substr(0, gt) + "\"/><child link=\"" + joints[i].substr(gt + 1) +
              "\"/></joint>";
    }
    return text + "</robot>";
  };
  const std::string twice =
      "URDF 'loop.urdf': link 'a' is the child of more than one joint, or of itself";
  EXPECT_EQ(message(robot({"base_link>a", "base_link>b", "a>a"})), twice);
  EXPECT_EQ(message(robot({"base_link>a", "a>b", "b>a"})), twice);
  EXPECT_EQ(message(robot({"base_link>a", "base_link>a", "base_link>b"})), twice);
  EXPECT_EQ(message(robot({"base_link>a", "b>b"})),
            "URDF 'loop.urdf': link 'b' is not connected to the root link 'base_link' (its joints "
            "make a loop)");
  std::string husky = readFile(kSourceDir + "/urdf/husky.urdf");
  const std::string parent = "<parent link=\"base_link\"/>\n    <child link=\"base_footprint\"/>";
  husky.replace(husky.find(parent), 26, "<parent link=\"base_footprint\"/>");
  EXPECT_EQ(message(husky),
            "URDF 'loop.urdf': link 'base_footprint' is not connected to the root link 'base_link' "
            "(its joints make a loop)");
}

// Link names quoted in URDF errors put their line breaks in them (a root link named
// "front_left\nwheel_link").
TEST(LoaderRegressions, UrdfErrorsEscapeLineBreaks) {
  const std::string text = R"(<robot name="r"><link name="base
link"/><link name="a"/><joint name="j" type="fixed"><parent link="a"/><child link="a"/></joint>
</robot>)";
  try {
    parseUrdfRobot(text, "two\nlines.urdf");
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(
        error.what(),
        "URDF 'two\\nlines.urdf': link 'a' is not connected to the root link 'base\\nlink' "
        "(its joints make a loop)");
  }
  EXPECT_STREQ(footprintOrError("/nonexistent/two\nlines.urdf").c_str(),
               "cannot open URDF '/nonexistent/two\\nlines.urdf'");
}
