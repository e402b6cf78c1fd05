// The path follower driving the simulated Husky along a path with a sharp corner.
#include <gtest/gtest.h>

#include <cmath>

#include "rrt_replanner/control/path_follower.h"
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

namespace {

// The farthest the simulated Husky strays from `path`, followed in `mode` at 1 m/s, and whether
// it arrived; `predicted` gets the rollout of the same follower from the start.
double worstCrossTrack(const std::vector<Pose2>& path, const Following mode, bool& reached,
                       std::vector<Pose2>& predicted, std::vector<Pose2>& driven) {
  const World world = loadWorld(std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/empty_arena.yaml");
  Simulation sim(world, SimParams{});
  FollowerParams params;
  params.max_linear = 1.0;
  params.goal_tolerance = 0.1;
  PathFollower follower(params);
  follower.setPath(path);
  predicted = rollout(follower, sim.robotPose(), FollowerCommand{}, 60.0, 0.05, mode);
  driven = {sim.robotPose()};
  double worst = 0.0;
  reached = false;
  for (int i = 0; i < 20 * 60 && !reached; ++i) {
    const FollowerCommand c = follower.update(sim.robotPose(), 1.0, mode);
    reached = c.reached;
    sim.command(c.linear, c.angular);
    sim.advance(0.05);
    driven.push_back(sim.robotPose());
    worst = std::max(worst, distanceToPath(path, sim.robotPose()));
  }
  return worst;
}

}  // namespace

TEST(PathFollower, DrivesTheEdgesExactlyWhenAsked) {
  // The right angle at (-8, -4): pure pursuit cuts it, edge following turns on the spot there.
  const std::vector<Pose2> path{{-8, -8, M_PI / 2}, {-8, -4, M_PI / 2}, {-2, -4, 0}};
  bool reached = false;
  std::vector<Pose2> predicted, driven;
  const double pursuit = worstCrossTrack(path, Following::kPursuit, reached, predicted, driven);
  EXPECT_TRUE(reached);
  const double edges = worstCrossTrack(path, Following::kEdges, reached, predicted, driven);
  EXPECT_TRUE(reached);
  EXPECT_LT(edges, 0.08) << "the edges, as the planner checked them";
  EXPECT_GT(pursuit, 2.0 * edges) << "pursuit cuts the corner (" << pursuit << " m)";
}

TEST(PathFollower, RolloutPredictsWhatTheHuskyDrives) {
  const std::vector<Pose2> path{{-8, -8, 0}, {-8, -4, M_PI / 2}, {-2, -4, 0}, {-2, 2, M_PI / 2}};
  for (const Following mode : {Following::kPursuit, Following::kEdges}) {
    bool reached = false;
    std::vector<Pose2> predicted, driven;
    worstCrossTrack(path, mode, reached, predicted, driven);
    ASSERT_TRUE(reached);
    // Over the first 3 s (twice what the replanner checks), step by step; measured: 0.10 m
    // (pursuit), 0.05 m (edges). Pure pursuit above cut the corner by 0.14 m, the edges 0.04 m.
    double worst = 0.0;
    for (size_t i = 0; i < 60 && i < predicted.size() && i < driven.size(); ++i) {
      worst =
          std::max(worst, std::hypot(predicted[i].x - driven[i].x, predicted[i].y - driven[i].y));
    }
    EXPECT_LT(worst, 0.15) << (mode == Following::kPursuit ? "pursuit" : "edges");
    // It ends where the follower stops: at the end of the path.
    EXPECT_LT(std::hypot(predicted.back().x + 2.0, predicted.back().y - 2.0), 0.15);
  }
}
