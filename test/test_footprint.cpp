// The planning footprint from the URDF's collision geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "rrt_replanner/world/urdf_footprint.h"

using namespace rrt_replanner;

namespace {

const std::string kHusky = std::string(RRT_REPLANNER_SOURCE_DIR) + "/urdf/husky.urdf";

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(Footprint, HuskyFromUrdf) {
  const Footprint f = footprintFromUrdf(kHusky);
  // Length: the chassis box (0.9874 m). Width: the wheels' outer faces, 2 x (0.2854 + 0.1143/2).
  EXPECT_NEAR(f.min_x, -0.4937, 1e-9);
  EXPECT_NEAR(f.max_x, 0.4937, 1e-9);
  EXPECT_NEAR(f.width(), 0.6851, 1e-9);
  EXPECT_NEAR(f.min_y, -f.max_y, 1e-12);
  EXPECT_NEAR(f.circumradius(), std::hypot(0.4937, 0.34255), 1e-9);
  EXPECT_NEAR(f.max_z, 0.03282 + 0.1651, 1e-9);  // the wheels' tops; the laser has no collision
}

TEST(Footprint, InflatedGrowsEverySide) {
  const Footprint f = Footprint::centered(1.0, 0.5).inflated(0.1);
  EXPECT_DOUBLE_EQ(f.length(), 1.2);
  EXPECT_DOUBLE_EQ(f.width(), 0.7);
  EXPECT_DOUBLE_EQ(f.min_x, -0.6);
}

TEST(Footprint, JointOriginsAndRootBelowBaseLink) {
  // base_footprint is the root here; a box on a child link offset by +1 m in x and turned by 90
  // degrees: 2 x 0.4 box becomes 0.4 x 2 around x = 1.
  const std::string urdf = writeTemp("offset.urdf", R"(<robot name="r">
  <link name="base_footprint"/>
  <link name="base_link"/>
  <link name="arm"><collision><origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/>
    <geometry><box size="2 0.4 0.1"/></geometry></collision></link>
  <joint name="j0" type="fixed"><parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="5 0 0.2"/></joint>
  <joint name="j1" type="continuous"><parent link="base_link"/><child link="arm"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
</robot>)");
  const Footprint f = footprintFromUrdf(urdf);
  EXPECT_NEAR(f.min_x, 0.8, 1e-9);
  EXPECT_NEAR(f.max_x, 1.2, 1e-9);
  EXPECT_NEAR(f.min_y, -1.0, 1e-9);
  EXPECT_NEAR(f.max_y, 1.0, 1e-9);
}

TEST(Footprint, MeshIsRejectedWithTheLinkName) {
  const std::string urdf = writeTemp("mesh.urdf", R"(<robot name="r"><link name="base_link">
  <collision><geometry><mesh filename="package://x/body.stl"/></geometry></collision></link></robot>)");
  try {
    footprintFromUrdf(urdf);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("base_link"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mesh"), std::string::npos) << e.what();
  }
}

TEST(Footprint, MissingBaseLinkIsAnError) {
  const std::string urdf = writeTemp("nobase.urdf", R"(<robot name="r"><link name="body">
  <collision><geometry><box size="1 1 1"/></geometry></collision></link></robot>)");
  EXPECT_THROW(footprintFromUrdf(urdf), std::runtime_error);
}

TEST(Footprint, NoCollisionGeometryIsAnError) {
  const std::string urdf =
      writeTemp("empty.urdf", R"(<robot name="r"><link name="base_link"/></robot>)");
  EXPECT_THROW(footprintFromUrdf(urdf), std::runtime_error);
}

TEST(Footprint, UnparsableAndMissingFiles) {
  EXPECT_THROW(footprintFromUrdf(writeTemp("broken.urdf", "<robot name=")), std::runtime_error);
  EXPECT_THROW(footprintFromUrdf("/nonexistent/robot.urdf"), std::runtime_error);
}
