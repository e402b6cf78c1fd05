// The planar narrowphase: hulls, the separating-axis test, and its agreement with FCL's GJK and
// with the oracle's own rectangle test.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "oracle.h"
#include "rrt_replanner/collision/convex_2d.h"
#include "rrt_replanner/collision/fcl_hull.h"

using namespace rrt_replanner;

TEST(Convex2d, HullOfTwoTranslatedSquaresIsAHexagon) {
  const Box2 square = Box2::centered(1.0, 1.0);
  const auto a = placedCorners(square, Pose2{0, 0, 0});
  const auto b = placedCorners(square, Pose2{2, 2, 0});
  Point2 points[8], hull[8];
  std::copy(a.begin(), a.end(), points);
  std::copy(b.begin(), b.end(), points + 4);
  ASSERT_EQ(convexHull(points, 8, hull), 6);
  for (int i = 0; i < 6; ++i) {  // counter-clockwise
    const Point2 &p = hull[i], &q = hull[(i + 1) % 6], &r = hull[(i + 2) % 6];
    EXPECT_GT((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x), 0.0);
  }
}

TEST(Convex2d, SweptHullCatchesWhatBothEndsMiss) {
  // A unit square jumping over a thin wall: neither end touches it, the sweep does.
  const Box2 square = Box2::centered(1.0, 1.0);
  const Box2 wall{-0.05, 0.05, -5.0, 5.0};
  const auto a = placedCorners(square, Pose2{-2, 0, 0});
  const auto b = placedCorners(square, Pose2{2, 0, 0});
  EXPECT_FALSE(polygonOverlapsRect(a.data(), 4, 0.0, wall));
  EXPECT_FALSE(polygonOverlapsRect(b.data(), 4, 0.0, wall));
  Point2 points[8], hull[8];
  std::copy(a.begin(), a.end(), points);
  std::copy(b.begin(), b.end(), points + 4);
  EXPECT_TRUE(polygonOverlapsRect(hull, convexHull(points, 8, hull), 0.0, wall));
}

TEST(Convex2d, TouchingCountsAndInflationIsConservative) {
  const Box2 box = Box2::centered(2.0, 2.0);
  const auto touching = placedCorners(Box2::centered(1.0, 1.0), Pose2{1.5, 0, 0});
  EXPECT_TRUE(polygonOverlapsRect(touching.data(), 4, 0.0, box));
  const auto apart = placedCorners(Box2::centered(1.0, 1.0), Pose2{1.6, 0, 0});
  EXPECT_FALSE(polygonOverlapsRect(apart.data(), 4, 0.0, box));
  EXPECT_TRUE(polygonOverlapsRect(apart.data(), 4, 0.11, box));
}

TEST(Convex2d, AgreesWithOracleAndFclOnRandomRectangles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), angle(-M_PI, M_PI), size(0.1, 2.0);
  int overlapping = 0;
  for (int i = 0; i < 3000; ++i) {
    const Box2 obstacle = Box2::centered(size(rng), size(rng));
    const Box2 robot = Box2::centered(size(rng), size(rng));
    const Pose2 pose{pos(rng), pos(rng), angle(rng)};
    const auto corners = placedCorners(robot, pose);
    const bool sat = polygonOverlapsRect(corners.data(), 4, 0.0, obstacle);
    const oracle::PlacedRect a{pose, robot};
    const oracle::PlacedRect b{Pose2{}, obstacle};
    EXPECT_EQ(sat, oracle::rectanglesOverlap(a, b)) << i;
    // FCL's GJK may disagree only when the two are within a hair of touching.
    const bool fcl_says = fclHullOverlapsRect(corners.data(), 4, 0.0, obstacle);
    if (fcl_says != sat) {
      EXPECT_EQ(polygonOverlapsRect(corners.data(), 4, 1e-6, obstacle),
                !polygonOverlapsRect(corners.data(), 4, -1e-6, obstacle))
          << "FCL disagrees away from touching, case " << i;
    }
    overlapping += sat;
  }
  EXPECT_GT(overlapping, 300);
  EXPECT_LT(overlapping, 2700);
}

TEST(Convex2d, RectanglesDistanceHandMadeCases) {
  const Box2 unit = Box2::centered(1.0, 1.0);
  const Pose2 origin{};
  // Edge to edge: apart, then touching, then overlapping, then one inside the other.
  EXPECT_DOUBLE_EQ(rectanglesDistance(unit, origin, unit, Pose2{3.0, 0.0, 0.0}), 2.0);
  EXPECT_DOUBLE_EQ(rectanglesDistance(unit, origin, unit, Pose2{1.0, 0.0, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(rectanglesDistance(unit, origin, unit, Pose2{0.5, 0.3, 0.7}), 0.0);
  EXPECT_DOUBLE_EQ(rectanglesDistance(Box2::centered(4.0, 4.0), origin, unit, Pose2{0.2, 0.1, 1.0}),
                   0.0);
  // Corner to corner, along the diagonal.
  EXPECT_NEAR(rectanglesDistance(unit, origin, unit, Pose2{2.0, 2.0, 0.0}), std::sqrt(2.0), 1e-12);
  // A corner of a square turned 45 degrees facing an edge, 0.25 m away, then touching it.
  const double half_diagonal = 0.5 * std::sqrt(2.0);
  EXPECT_NEAR(rectanglesDistance(unit, origin, unit, Pose2{0.75 + half_diagonal, 0.0, M_PI / 4}),
              0.25, 1e-12);
  EXPECT_NEAR(rectanglesDistance(unit, origin, unit, Pose2{0.5 + half_diagonal, 0.0, M_PI / 4}),
              0.0, 1e-12);
  // An edge facing the other's corner: the same answer with the roles swapped.
  EXPECT_NEAR(rectanglesDistance(unit, Pose2{0.75 + half_diagonal, 0.0, M_PI / 4}, unit, origin),
              0.25, 1e-12);
  // A footprint off its frame's origin (base_link behind the centre) turned half a turn.
  const Box2 footprint{-0.2, 0.8, -0.3, 0.3};
  EXPECT_NEAR(rectanglesDistance(footprint, Pose2{0.0, 0.0, M_PI}, unit, Pose2{-2.0, 0.0, 0.0}),
              0.7, 1e-12);
}

TEST(Convex2d, RectanglesDistanceAgreesWithBruteForceOnRandomPoses) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-2.5, 2.5), angle(-M_PI, M_PI), size(0.1, 1.5),
      offset(-0.3, 0.3);
  const double spacing = 0.01;
  int touching = 0;
  for (int i = 0; i < 300; ++i) {
    const auto random_rect = [&] {
      const double cx = offset(rng), cy = offset(rng), sx = size(rng), sy = size(rng);
      return Box2{cx - 0.5 * sx, cx + 0.5 * sx, cy - 0.5 * sy, cy + 0.5 * sy};
    };
    const Box2 a = random_rect(), b = random_rect();
    const Pose2 pa{pos(rng), pos(rng), angle(rng)}, pb{pos(rng), pos(rng), angle(rng)};
    const double exact = rectanglesDistance(a, pa, b, pb);
    const double brute =
        oracle::rectanglesDistance(oracle::PlacedRect{pa, a}, oracle::PlacedRect{pb, b}, spacing);
    EXPECT_GE(exact, 0.0) << i;
    EXPECT_LE(exact, brute + 1e-9) << i;
    EXPECT_LE(brute - exact, spacing + 1e-9) << i;
    EXPECT_NEAR(exact, rectanglesDistance(b, pb, a, pa), 1e-12) << i;
    touching += exact == 0.0;
  }
  // Both kinds of case are drawn.
  EXPECT_GT(touching, 20);
  EXPECT_LT(touching, 280);
}

TEST(Convex2d, SegmentDistanceAgreesWithPointsAlongTheSegment) {
  // The least distance to the rectangle of 2001 points along the segment is at most 1 mm more
  // than the exact one (the segments are at most 4 m long), and never less.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> pos(-2.0, 2.0);
  const Box2 rect{-0.5, 1.0, -0.25, 0.4};
  int meeting = 0;
  for (int i = 0; i < 300; ++i) {
    const Point2 a{pos(rng), pos(rng)};
    const Point2 b = i % 10 == 0 ? a : Point2{pos(rng), pos(rng)};
    const double exact = std::sqrt(squaredSegmentDistance(rect, a, b));
    double sampled = rect.distanceTo(a);
    for (int k = 1; k <= 2000; ++k) {
      const double f = k / 2000.0;
      sampled =
          std::min(sampled, rect.distanceTo(Point2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)}));
    }
    EXPECT_LE(exact, sampled + 1e-12) << i;
    EXPECT_LE(sampled - exact, 1e-3) << i;
    EXPECT_NEAR(exact, std::sqrt(squaredSegmentDistance(rect, b, a)), 1e-12) << i;
    meeting += exact == 0.0;
  }
  EXPECT_GT(meeting, 20);
  EXPECT_LT(meeting, 280);
  // Along a side and through a corner: touching is meeting.
  EXPECT_EQ(squaredSegmentDistance(rect, Point2{-2.0, 0.4}, Point2{2.0, 0.4}), 0.0);
  EXPECT_EQ(squaredSegmentDistance(rect, Point2{0.0, 0.9}, Point2{1.5, -0.6}), 0.0);
  EXPECT_DOUBLE_EQ(squaredSegmentDistance(rect, Point2{-2.0, 1.4}, Point2{2.0, 1.4}), 1.0);
}
