// The path follower driving the simulated Husky along a path with a sharp corner.
#include <gtest/gtest.h>

#include <cmath>

#include "rrt_replanner/planning/path_follower.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

double distanceToPath(const std::vector<Pose2>& path, const Pose2& p) {
  double best = 1e9;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Pose2 &a = path[i], &b = path[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double t =
        std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y));
  }
  return best;
}

}  // namespace

TEST(PathFollower, FollowsAPathWithACornerAndStopsAtTheGoal) {
  const World world = loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/empty_arena.yaml");
  Simulation sim(world, SimParams{});
  // From the start (-8, -8) facing +x: back-left first (a turn on the spot), then a right angle.
  const std::vector<Pose2> path{{-8, -8, 0}, {-8, -4, M_PI / 2}, {-2, -4, 0}, {-2, 2, M_PI / 2}};
  PathFollower follower;
  follower.setPath(path);
  double worst = 0.0;
  bool reached = false;
  for (int i = 0; i < 20 * 60 && !reached; ++i) {  // 20 Hz for at most a minute
    const FollowerCommand c = follower.update(sim.robotPose());
    reached = c.reached;
    EXPECT_LE(std::abs(c.linear), 1.0);
    EXPECT_LE(std::abs(c.angular), 2.0);
    sim.command(c.linear, c.angular);
    sim.advance(0.05);
    worst = std::max(worst, distanceToPath(path, sim.robotPose()));
  }
  ASSERT_TRUE(reached) << "at " << sim.robotPose().x << ", " << sim.robotPose().y;
  EXPECT_LT(std::hypot(sim.robotPose().x + 2.0, sim.robotPose().y - 2.0), 0.6);
  EXPECT_LT(worst, 0.5) << "cross-track error";
  EXPECT_LT(sim.time(), 40.0);
  sim.advance(1.0);  // the last command was a stop
  EXPECT_LT(std::hypot(sim.robotTwist().vx, sim.robotTwist().vy), 0.05);
}

TEST(PathFollower, EmptyPathMeansReached) {
  PathFollower follower;
  EXPECT_TRUE(follower.update(Pose2{}).reached);
}
