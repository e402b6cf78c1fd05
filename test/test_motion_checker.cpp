// The motion checker against exact cases and against the independent oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <thread>

#include "oracle.h"
#include "rrt_replanner/collision/world_checker.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

// A 10 x 10 arena with one 2 x 2 block at the origin; robot 1.0 x 0.6.
struct BoxWorld {
  Arena arena{10.0, 10.0, 0.5, 1.0, {}};
  Footprint robot = Footprint::centered(1.0, 0.6);
  MotionChecker checker(double margin = 0.0, std::vector<MovingObstacleModel> moving = {}) const {
    CheckerParams params;
    params.margin = margin;
    auto scene = std::make_shared<const StaticScene>(
        arena, std::vector<OrientedBox>{OrientedBox{"block", Pose2{0, 0, 0}, 2.0, 2.0, 1.0}});
    return MotionChecker(scene, robot, std::move(moving), params);
  }
};

}  // namespace

TEST(MotionChecker, PoseChecks) {
  const MotionChecker checker = BoxWorld().checker();
  EXPECT_FALSE(checker.checkPose(Pose2{-3, 0, 0}).collides);
  EXPECT_TRUE(checker.checkPose(Pose2{0.5, 0.5, 1.0}).collides);
  EXPECT_EQ(checker.checkPose(Pose2{0.5, 0.5, 1.0}).obstacle, "block");
  // Front face exactly on the block's face: touching is a collision.
  EXPECT_TRUE(checker.checkPose(Pose2{-1.5, 0, 0}).collides);
  EXPECT_FALSE(checker.checkPose(Pose2{-1.5 - 1e-5, 0, 0}).collides);
  // Outside the arena: invalid, whatever the walls.
  const CheckResult outside = checker.checkPose(Pose2{7, 0, 0});
  EXPECT_TRUE(outside.collides);
  EXPECT_EQ(outside.obstacle, "arena");
  // Touching the wall from inside.
  EXPECT_TRUE(checker.checkPose(Pose2{4.5, 0, 0}).collides);
  EXPECT_EQ(checker.checkPose(Pose2{4.5, 0, 0}).obstacle, "wall_east");
}

TEST(MotionChecker, MarginInflatesTheFootprint) {
  EXPECT_FALSE(BoxWorld().checker(0.0).checkPose(Pose2{-1.55, 0, 0}).collides);
  EXPECT_TRUE(BoxWorld().checker(0.1).checkPose(Pose2{-1.55, 0, 0}).collides);
}

TEST(MotionChecker, TranslationIsExact) {
  const MotionChecker checker = BoxWorld().checker();
  // Passing above the block with the robot's lower side 1 mm clear of, or 1 mm into, its top.
  EXPECT_FALSE(checker.checkEdge(Pose2{-3, 1.301, 0}, Pose2{3, 1.301, 0}).collides);
  EXPECT_TRUE(checker.checkEdge(Pose2{-3, 1.299, 0}, Pose2{3, 1.299, 0}).collides);
  // Jumping over the block's corner diagonally: both ends are free, the sweep is not.
  EXPECT_FALSE(checker.checkPose(Pose2{-1.6, 1.6, -M_PI / 4}).collides);
  EXPECT_FALSE(checker.checkPose(Pose2{1.6, -1.6, -M_PI / 4}).collides);
  EXPECT_TRUE(checker.checkEdge(Pose2{-1.6, 1.6, -M_PI / 4}, Pose2{1.6, -1.6, -M_PI / 4}).collides);
}

TEST(MotionChecker, TimeOfContactOfAStraightDrive) {
  const MotionChecker checker = BoxWorld().checker();
  // Front face starts 2 m from the block's face; at 0.5 m/s contact comes at t0 + 4 s.
  const CheckResult r = checker.checkEdge(Pose2{-3.5, 0, 0}, Pose2{0, 0, 0}, 10.0);
  ASSERT_TRUE(r.collides);
  EXPECT_NEAR(r.time_of_contact, 14.0, 2e-3);
  EXPECT_LE(r.time_of_contact, 14.0 + 1e-9) << "never later than the real contact";
  EXPECT_EQ(r.obstacle, "block");
  // Over [t0, t1] = [10, 12] the same drive is twice as fast: 3.5 m in 2 s, contact at 10 + 2/1.75.
  const CheckResult fast = checker.checkEdge(Pose2{-3.5, 0, 0}, Pose2{0, 0, 0}, 10.0, 12.0);
  EXPECT_NEAR(fast.time_of_contact, 10.0 + 2.0 / 1.75, 2e-3);
}

TEST(MotionChecker, BackingStraightKeepsTheYaw) {
  const MotionChecker checker = BoxWorld().checker();
  // Facing away from the block, its rear 1 m from the block's face: backing 0.9 m is free,
  // 1.1 m is not (contact after 1 m at 0.5 m/s: t = 2 s); the same moves forward are free.
  const Pose2 pose{2.5, 0, 0};
  const EdgeMotion back = EdgeMotion::straight(pose, -0.9, 0.0, 1.8);
  ASSERT_EQ(back.phaseCount(), 1);
  EXPECT_NEAR(back.at(1.8).x, 1.6, 1e-12);
  EXPECT_EQ(back.at(0.9).yaw, 0.0);
  EXPECT_FALSE(checker.checkMotion(back).collides);
  const CheckResult hit = checker.checkMotion(EdgeMotion::straight(pose, -1.1, 0.0, 2.2));
  ASSERT_TRUE(hit.collides);
  EXPECT_NEAR(hit.time_of_contact, 2.0, 2e-3);
  EXPECT_FALSE(checker.checkMotion(EdgeMotion::straight(pose, 1.1, 0.0, 2.2)).collides);
  EXPECT_THROW(EdgeMotion::straight(pose, -1.0, 1.0, 1.0), std::invalid_argument);
}

TEST(MotionChecker, RotationPhaseIsChecked) {
  const MotionChecker checker = BoxWorld().checker();
  // Turning in place 0.05 m from the block: ends are free (facing along the face), the turn is
  // not (a corner swings through).
  const Pose2 start{0, -1.3 - 0.05, 0.0};
  EXPECT_FALSE(checker.checkPose(start).collides);
  const Pose2 turned{0, -1.35, M_PI};  // the same rectangle after a half turn
  EXPECT_FALSE(checker.checkPose(turned).collides);
  EXPECT_TRUE(checker.checkEdge(start, turned).collides);
}

TEST(MotionChecker, BadInputIsNeverValid) {
  const MotionChecker checker = BoxWorld().checker();
  const CheckResult nan = checker.checkEdge(Pose2{-3, 0, 0}, Pose2{NAN, 0, 0});
  EXPECT_TRUE(nan.collides);
  EXPECT_EQ(nan.obstacle, "invalid_input");
  EXPECT_THROW(checker.checkEdge(Pose2{-3, 0, 0}, Pose2{-2, 0, 0}, 5.0, 4.0),
               std::invalid_argument);
  CheckerParams bad;
  bad.margin = -1.0;
  EXPECT_THROW(MotionChecker(std::make_shared<const StaticScene>(Arena{1, 1, 1, 1, {}},
                                                                 std::vector<OrientedBox>{}),
                             Footprint::centered(1, 1), {}, bad),
               std::invalid_argument);
}

TEST(MotionChecker, WaitingRobotIsHitByAnObstacle) {
  // An obstacle patrols along y = 0 through x in [-4, 4]; the robot waits at (2, 0).
  auto trajectory = std::make_shared<const PathTrajectory>(std::vector<Point2>{{-4, -2}, {4, -2}},
                                                           PathMode::kPatrol, 1.0);
  BoxWorld world;
  const MotionChecker checker =
      world.checker(0.0, {MovingObstacleModel{"bot", Footprint::centered(1.0, 0.6), trajectory}});
  const Pose2 wait{2, -2, M_PI / 2};
  // The obstacle's front (x + 0.5) reaches the robot's side (x = 2 - 0.3) at t = 1.7 - (-4) - ...
  const CheckResult r = checker.checkEdge(wait, wait, 0.0, 10.0);
  ASSERT_TRUE(r.collides);
  EXPECT_EQ(r.obstacle, "bot");
  EXPECT_NEAR(r.time_of_contact, (1.7 - 0.5) - (-4.0), 2e-3);
  EXPECT_FALSE(checker.checkEdge(wait, wait, 0.0, 5.1).collides);
}

TEST(MotionChecker, ChecksAgainstWhatItIsAsked) {
  // A patrol along y = -2 from x = -4 at 1 m/s; the robot drives north at x = 2 (through it at
  // about t = 5) or east through the block.
  auto trajectory = std::make_shared<const PathTrajectory>(std::vector<Point2>{{-4, -2}, {4, -2}},
                                                           PathMode::kPatrol, 1.0);
  const MotionChecker checker = BoxWorld().checker(
      0.0, {MovingObstacleModel{"bot", Footprint::centered(1.0, 0.6), trajectory}});
  const Pose2 south{2, -4, M_PI / 2}, north{2, -0.5, M_PI / 2};
  const double t0 = 3.0;  // the crossing takes 7 s at 0.5 m/s: the obstacle arrives meanwhile
  EXPECT_EQ(checker.checkEdge(south, north, t0).obstacle, "bot");
  EXPECT_EQ(checker.checkMovingEdge(south, north, t0).obstacle, "bot");
  EXPECT_FALSE(
      checker.checkMotion(EdgeMotion(south, north, t0, checker.params().timing), Against::kStatic)
          .collides);
  const Pose2 west{-3, 0, 0}, east{3, 0, 0};
  EXPECT_EQ(checker.checkEdge(west, east, 0.0).obstacle, "block");
  EXPECT_FALSE(checker.checkMovingEdge(west, east, 0.0).collides);
  EXPECT_EQ(checker.checkStaticEdge(west, east).obstacle, "block");
  // Outside the arena is what never moves, too.
  EXPECT_FALSE(checker.checkMovingEdge(Pose2{7, 3, 0}, Pose2{7, 4, 0}, 0.0).collides);
  EXPECT_TRUE(checker.checkMovingEdge(Pose2{NAN, 3, 0}, east, 0.0).collides);
}

namespace {

struct RandomCase {
  oracle::Edge edge;
  double margin;
};

// Edges near the blocks and the moving obstacles of `world`.
std::vector<RandomCase> casesNear(const World& world, const size_t count, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), angle(-M_PI, M_PI);
  std::vector<RandomCase> cases;
  const size_t targets = world.blocks.size() + world.moving_obstacles.size();
  while (cases.size() < count) {
    const size_t target = static_cast<size_t>(unit(rng) * targets) % targets;
    double cx, cy, t0 = unit(rng) * 120.0, reach;
    if (target < world.blocks.size()) {
      const OrientedBox& b = world.blocks[target];
      cx = b.center.x, cy = b.center.y;
      reach = 0.5 * std::hypot(b.size_x, b.size_y) + 1.5;
    } else {
      const Pose2 p = world.moving_obstacles[target - world.blocks.size()].trajectory->pose(t0);
      cx = p.x, cy = p.y;
      reach = 3.0;
    }
    const double r = reach * std::sqrt(unit(rng)), a = angle(rng);
    oracle::Edge e;
    e.from = Pose2{cx + r * std::cos(a), cy + r * std::sin(a), angle(rng)};
    const double kind = unit(rng);
    const double length = 1.5 * unit(rng), direction = angle(rng);
    e.to = Pose2{e.from.x + length * std::cos(direction), e.from.y + length * std::sin(direction),
                 kind < 0.3 ? angle(rng) : direction};
    e.t0 = t0;
    if (kind > 0.9) {  // waiting in place
      e.to = e.from;
      e.t1 = t0 + 5.0 * unit(rng);
    } else if (kind > 0.7) {  // stretched or compressed in time
      e.t1 = t0 + 0.1 + 8.0 * unit(rng);
    }
    const double margin = unit(rng) < 0.5 ? 0.0 : 0.1;
    cases.push_back(RandomCase{e, margin});
  }
  return cases;
}

struct Tally {
  int misses = 0, late = 0, false_alarms = 0, colliding = 0, total = 0;
};

Tally compareWithOracle(const World& world, const std::vector<RandomCase>& cases,
                        const Narrowphase narrowphase) {
  const std::vector<oracle::Obstacle> obstacles = oracle::obstaclesOf(world, true);
  CheckerParams params;
  params.narrowphase = narrowphase;
  std::map<double, MotionChecker> checkers;
  for (const double margin : {0.0, 0.1}) {
    params.margin = margin;
    checkers.emplace(margin, makeWorldChecker(world, params, WorldObstacles::kWithMoving));
  }
  Tally tally;
  for (const RandomCase& c : cases) {
    const MotionChecker& checker = checkers.at(c.margin);
    const oracle::Edge& e = c.edge;
    const CheckResult r = e.t1 >= 0 ? checker.checkEdge(e.from, e.to, e.t0, e.t1)
                                    : checker.checkEdge(e.from, e.to, e.t0);
    const oracle::Result truth =
        oracle::check(e, world.robot().footprint, c.margin, obstacles, world.arena, 0.005);
    ++tally.total;
    tally.colliding += truth.collides;
    if (truth.collides && !r.collides) {
      ++tally.misses;
      ADD_FAILURE() << "missed: from " << e.from.x << "," << e.from.y << "," << e.from.yaw << " to "
                    << e.to.x << "," << e.to.y << "," << e.to.yaw << " t0 " << e.t0 << " t1 "
                    << e.t1 << " margin " << c.margin << " oracle: " << truth.obstacle << " at "
                    << truth.first_time;
    } else if (truth.collides && r.time_of_contact > truth.first_time + 2e-3) {
      ++tally.late;
      ADD_FAILURE() << "late contact: " << r.time_of_contact << " > " << truth.first_time;
    } else if (!truth.collides && r.collides) {
      // Grazing within a centimetre is the conservative side; more is a real false alarm.
      const oracle::Result grown =
          oracle::check(e, world.robot().footprint, c.margin, obstacles, world.arena, 0.005, 0.01);
      tally.false_alarms += !grown.collides;
    }
  }
  return tally;
}

}  // namespace

TEST(MotionChecker, NeverMissesAgainstOracleOnTheReportWorld) {
  const World world = loadWorld(kWorlds + "report.yaml");
  std::mt19937_64 rng(2026);
  const std::vector<RandomCase> cases = casesNear(world, 10000, rng);
  const Tally tally = compareWithOracle(world, cases, Narrowphase::kSeparatingAxes);
  EXPECT_EQ(tally.misses, 0);
  EXPECT_EQ(tally.late, 0);
  EXPECT_LE(tally.false_alarms, tally.total / 200) << "false alarms beyond 1 cm";
  // The cases must be a real test: many collide, many do not.
  EXPECT_GT(tally.colliding, tally.total / 5);
  EXPECT_LT(tally.colliding, tally.total * 4 / 5);
}

TEST(MotionChecker, NeverMissesAgainstOracleInTheNarrowGap) {
  const World world = loadWorld(kWorlds + "narrow_gap.yaml");
  std::mt19937_64 rng(11);
  const Tally tally =
      compareWithOracle(world, casesNear(world, 3000, rng), Narrowphase::kSeparatingAxes);
  EXPECT_EQ(tally.misses, 0);
  EXPECT_EQ(tally.late, 0);
  EXPECT_LE(tally.false_alarms, tally.total / 200);
}

TEST(MotionChecker, FclNarrowphaseNeverMissesEither) {
  const World world = loadWorld(kWorlds + "report.yaml");
  std::mt19937_64 rng(5);
  const Tally tally = compareWithOracle(world, casesNear(world, 1500, rng), Narrowphase::kFclGjk);
  EXPECT_EQ(tally.misses, 0);
  EXPECT_EQ(tally.late, 0);
  EXPECT_LE(tally.false_alarms, tally.total / 200);
}

TEST(MotionChecker, SameAnswersFromSeveralThreads) {
  const World world = loadWorld(kWorlds + "report.yaml");
  const MotionChecker checker =
      makeWorldChecker(world, CheckerParams{}, WorldObstacles::kWithMoving);
  std::mt19937_64 rng(3);
  const std::vector<RandomCase> cases = casesNear(world, 3000, rng);
  const auto run = [&](std::vector<double>& out) {
    for (const RandomCase& c : cases) {
      out.push_back(checker.checkEdge(c.edge.from, c.edge.to, c.edge.t0).time_of_contact);
    }
  };
  std::vector<double> a, b, c;
  std::thread ta(run, std::ref(a)), tb(run, std::ref(b));
  run(c);
  ta.join();
  tb.join();
  ASSERT_EQ(a.size(), c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_TRUE((std::isnan(a[i]) && std::isnan(c[i])) || a[i] == c[i]) << i;
    EXPECT_TRUE((std::isnan(b[i]) && std::isnan(c[i])) || b[i] == c[i]) << i;
  }
}

TEST(StaticScene, CandidatesInOrderAreTheBroadphasesBoxes) {
  // A scene scanned (a few boxes) and one left to the broadphase (many): the same boxes as the
  // broadphase's, in the order of their indices, for random queries that meet some, all or none.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> position(-14.0, 14.0), size(0.2, 3.0), yaw(-M_PI, M_PI);
  for (const int count : {7, 200}) {
    std::vector<OrientedBox> boxes;
    for (int i = 0; i < count; ++i) {
      boxes.push_back(OrientedBox{"b" + std::to_string(i),
                                  Pose2{position(rng), position(rng), yaw(rng)}, size(rng),
                                  size(rng), 1.0});
    }
    const StaticScene scene(Arena{30.0, 30.0, 0.5, 1.0, {}}, boxes);
    int met = 0;
    for (int i = 0; i < 500; ++i) {
      const Point2 corner{position(rng), position(rng)};
      const Box2 query = Box2::around(corner).including(
          Point2{corner.x + 2.0 * size(rng), corner.y + 2.0 * size(rng)});
      std::vector<int> broadphase{-1}, in_order{-1};  // both append
      scene.candidates(query, broadphase);
      scene.candidatesInOrder(query, in_order);
      std::sort(broadphase.begin(), broadphase.end());
      ASSERT_EQ(in_order, broadphase) << count << " boxes, query " << i;
      met += in_order.size() > 1;
    }
    EXPECT_GT(met, 50) << count;
  }
}
