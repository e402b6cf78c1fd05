// The package's share directory, where the programs find their data at run time: here the devel
// space's, which links the sources' folders (an install space's is test/install_space_demo.py's).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "rrt_replanner/world/package_share.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner {
namespace {

bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

TEST(PackageShare, HoldsTheUrdfAndTheWorlds) {
  const std::string share = packageShareDirectory();
  EXPECT_TRUE(endsWith(share, "/share/rrt_replanner")) << share;
  EXPECT_TRUE(std::filesystem::is_regular_file(share + "/urdf/husky.urdf")) << share;
  EXPECT_TRUE(std::filesystem::is_regular_file(share + "/worlds/report.yaml")) << share;
}

TEST(PackageShare, IsWhereUrdfNamesResolveUnlessTheEnvironmentSaysOtherwise) {
  const char* const set = std::getenv("RRT_REPLANNER_URDF_DIR");
  const std::string saved = set != nullptr ? set : "";
  unsetenv("RRT_REPLANNER_URDF_DIR");
  EXPECT_EQ(urdfDirectory(), packageShareDirectory() + "/urdf");
  setenv("RRT_REPLANNER_URDF_DIR", "/elsewhere/urdf", 1);
  EXPECT_EQ(urdfDirectory(), "/elsewhere/urdf");
  if (set != nullptr) {
    setenv("RRT_REPLANNER_URDF_DIR", saved.c_str(), 1);
  } else {
    unsetenv("RRT_REPLANNER_URDF_DIR");
  }
}

}  // namespace
}  // namespace rrt_replanner
