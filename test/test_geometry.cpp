#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rrt_replanner/world/geometry.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {
namespace {

void expectNear(const Pose2& actual, const Pose2& expected, const double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(shortestRotation(expected.yaw, actual.yaw), 0.0, tolerance);
}

Pose2 randomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const double x = coordinate(rng);
  const double y = coordinate(rng);
  return Pose2{x, y, angle(rng)};
}

TEST(Angles, WrapIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), -M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), -M_PI);
  EXPECT_NEAR(wrapAngle(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0 * M_PI / 2.0), M_PI / 2.0, 1e-12);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrapAngle(a);
    EXPECT_GE(w, -M_PI);
    EXPECT_LT(w, M_PI);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-12);
  }
}

TEST(Angles, ShortestRotationTakesTheShortWayRound) {
  EXPECT_NEAR(shortestRotation(0.1, -0.1), -0.2, 1e-12);
  EXPECT_NEAR(shortestRotation(3.0, -3.0), 2.0 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(shortestRotation(-3.0, 3.0), 6.0 - 2.0 * M_PI, 1e-12);
}

TEST(Rotation2, QuarterTurnAndBack) {
  const Rotation2 quarter(M_PI / 2.0);
  const Point2 p = quarter.rotate(Point2{1.0, 2.0});
  EXPECT_NEAR(p.x, -2.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  const Point2 back = quarter.unrotate(p);
  EXPECT_NEAR(back.x, 1.0, 1e-12);
  EXPECT_NEAR(back.y, 2.0, 1e-12);
}

TEST(Transform2, AppliesTheRotationThenTheTranslation) {
  const Pose2 frame{1.0, -1.0, M_PI / 2.0};
  const Point2 p = apply(frame, Point2{2.0, 0.0});  // 2 m ahead of a frame facing +y
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  const Point2 local = inFrame(frame, p);
  EXPECT_NEAR(local.x, 2.0, 1e-12);
  EXPECT_NEAR(local.y, 0.0, 1e-12);
  const Transform2 transform(frame);
  EXPECT_EQ(transform.apply(Point2{0.3, 0.7}).x, apply(frame, Point2{0.3, 0.7}).x);
  EXPECT_EQ(transform.applyInverse(p).y, local.y);
}

TEST(Pose2Algebra, ComposeWithTheInverseIsTheIdentity) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const Pose2 a = randomPose(rng);
    expectNear(compose(a, inverse(a)), Pose2{}, 1e-12);
    expectNear(compose(inverse(a), a), Pose2{}, 1e-12);
  }
}

TEST(Pose2Algebra, ComposeIsAssociativeAndInFrameUndoesIt) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Pose2 a = randomPose(rng), b = randomPose(rng), c = randomPose(rng);
    expectNear(compose(compose(a, b), c), compose(a, compose(b, c)), 1e-9);
    expectNear(inFrame(a, compose(a, b)), b, 1e-9);
    expectNear(compose(a, b), compose(a, Pose2{b.x, b.y, b.yaw + 2.0 * M_PI}), 1e-9);
  }
}

TEST(Pose2Algebra, ComposeWrapsTheYaw) {
  const Pose2 turned = compose(Pose2{0.0, 0.0, 3.0}, Pose2{0.0, 0.0, 3.0});
  EXPECT_NEAR(turned.yaw, 6.0 - 2.0 * M_PI, 1e-12);
  // inFrame keeps a signed difference of yaws, unwrapped.
  EXPECT_NEAR(inFrame(Pose2{0.0, 0.0, -3.0}, Pose2{0.0, 0.0, 3.0}).yaw, 6.0, 1e-12);
}

TEST(Pose2Algebra, AheadMovesAlongTheHeading) {
  const Pose2 p = ahead(Pose2{1.0, 1.0, M_PI / 4.0}, std::sqrt(2.0));
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.yaw, M_PI / 4.0);
  const Pose2 back = ahead(p, -std::sqrt(2.0));
  EXPECT_NEAR(back.x, 1.0, 1e-12);
  EXPECT_NEAR(back.y, 1.0, 1e-12);
}

TEST(Box2, CenteredSizesAndGrown) {
  const Box2 box = Box2::centered(2.0, 1.0);
  EXPECT_DOUBLE_EQ(box.min_x, -1.0);
  EXPECT_DOUBLE_EQ(box.max_y, 0.5);
  EXPECT_DOUBLE_EQ(box.length(), 2.0);
  EXPECT_DOUBLE_EQ(box.width(), 1.0);
  const Box2 grown = box.grown(0.25);
  EXPECT_DOUBLE_EQ(grown.min_x, -1.25);
  EXPECT_DOUBLE_EQ(grown.max_x, 1.25);
  EXPECT_DOUBLE_EQ(grown.min_y, -0.75);
  EXPECT_DOUBLE_EQ(grown.max_y, 0.75);
}

TEST(Box2, UnionsHoldBothParts) {
  const Point2 points[3] = {{1.0, 2.0}, {-1.0, 5.0}, {0.5, -3.0}};
  const Box2 bounds = Box2::bounding(points, 3);
  EXPECT_DOUBLE_EQ(bounds.min_x, -1.0);
  EXPECT_DOUBLE_EQ(bounds.max_x, 1.0);
  EXPECT_DOUBLE_EQ(bounds.min_y, -3.0);
  EXPECT_DOUBLE_EQ(bounds.max_y, 5.0);
  const Box2 one = Box2::around(Point2{4.0, 4.0});
  EXPECT_DOUBLE_EQ(one.length(), 0.0);
  EXPECT_TRUE(one.contains(Point2{4.0, 4.0}));
  const Box2 both = bounds.united(one);
  EXPECT_DOUBLE_EQ(both.max_x, 4.0);
  EXPECT_DOUBLE_EQ(both.min_y, -3.0);
  EXPECT_DOUBLE_EQ(bounds.including(Point2{-2.0, 0.0}).min_x, -2.0);
  EXPECT_DOUBLE_EQ(bounds.including(Point2{-2.0, 0.0}).max_y, 5.0);
}

TEST(Box2, OverlapsAndContainsCountTheBorder) {
  const Box2 unit{0.0, 1.0, 0.0, 1.0};
  EXPECT_TRUE(unit.overlaps(Box2{1.0, 2.0, 0.5, 0.7}));  // touching
  EXPECT_FALSE(unit.overlaps(Box2{1.1, 2.0, 0.5, 0.7}));
  EXPECT_FALSE(unit.overlaps(Box2{0.2, 0.4, -2.0, -0.1}));
  EXPECT_TRUE(unit.overlaps(Box2{-5.0, 5.0, -5.0, 5.0}));  // around it
  EXPECT_TRUE(unit.contains(Point2{1.0, 0.0}));
  EXPECT_FALSE(unit.contains(Point2{1.0, -1e-12}));
}

TEST(Box2, DistanceToAPoint) {
  const Box2 r{0.0, 1.0, 0.0, 1.0};
  EXPECT_DOUBLE_EQ(r.distanceTo(Point2{0.5, 0.5}), 0.0);
  EXPECT_DOUBLE_EQ(r.distanceTo(Point2{2.0, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(r.distanceTo(Point2{0.5, -0.25}), 0.25);
  EXPECT_DOUBLE_EQ(r.distanceTo(Point2{4.0, 5.0}), 5.0);  // nearest at the corner (1, 1)
  EXPECT_DOUBLE_EQ(r.squaredDistanceTo(Point2{4.0, 5.0}), 25.0);
}

TEST(Box2, RadiiAboutTheOrigin) {
  // A footprint whose base_link sits behind its centre.
  const Box2 footprint{-0.2, 0.8, -0.3, 0.4};
  EXPECT_DOUBLE_EQ(footprint.circumradius(), std::hypot(0.8, 0.4));
  EXPECT_DOUBLE_EQ(footprint.inscribedRadius(), 0.2);
  EXPECT_DOUBLE_EQ((Box2{0.1, 0.4, -0.3, 0.3}).inscribedRadius(), 0.0);  // origin outside
  EXPECT_DOUBLE_EQ(Box2::centered(6.0, 8.0).circumradius(), 5.0);
}

TEST(OrientedBox, BoundsAndContainsFollowTheYaw) {
  const OrientedBox box{"b", Pose2{1.0, 2.0, M_PI / 2.0}, 4.0, 2.0, 1.0};  // long along +y
  const Box2 bounds = box.bounds();
  EXPECT_NEAR(bounds.min_x, 0.0, 1e-12);
  EXPECT_NEAR(bounds.max_x, 2.0, 1e-12);
  EXPECT_NEAR(bounds.min_y, 0.0, 1e-12);
  EXPECT_NEAR(bounds.max_y, 4.0, 1e-12);
  EXPECT_TRUE(box.contains(Point2{1.0, 3.9}));
  EXPECT_FALSE(box.contains(Point2{2.5, 2.0}));
  const OrientedBox diamond{"d", Pose2{0.0, 0.0, M_PI / 4.0}, 2.0, 2.0, 1.0};
  EXPECT_NEAR(diamond.bounds().max_x, std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(diamond.contains(Point2{0.9, 0.9}));  // inside the bounds, outside the box
  EXPECT_TRUE(diamond.contains(Point2{1.4, 0.0}));
}

}  // namespace
}  // namespace rrt_replanner
