// Exact planar geometry for the narrowphase: rectangles, convex hulls of their corners, and a
// separating-axis test. The swept area of a rectangle that translates is exactly the convex hull
// of the rectangle at both ends (doc/design.md, "The motion checker: why the swept check cannot
// miss"), so one separating-axis test of that hull is an exact continuous check of a translation.
#pragma once

#include <array>

#include "rrt_replanner/world/footprint.h"
#include "rrt_replanner/world/pose2.h"

namespace rrt_replanner {

// A rectangle aligned with the axes of its frame (a footprint in base_link, a block in its own
// frame).
struct AlignedRect {
  double min_x{0.0};
  double max_x{0.0};
  double min_y{0.0};
  double max_y{0.0};

  static AlignedRect of(const Footprint& f) { return {f.min_x, f.max_x, f.min_y, f.max_y}; }
  static AlignedRect centered(double size_x, double size_y) {
    return {-0.5 * size_x, 0.5 * size_x, -0.5 * size_y, 0.5 * size_y};
  }
  AlignedRect grown(double d) const { return {min_x - d, max_x + d, min_y - d, max_y + d}; }
  // Largest distance from the frame's origin to the rectangle.
  double radiusAboutOrigin() const;
  // Radius of the largest disk about the frame's origin inside the rectangle (0 when the origin
  // is not inside): the part of a footprint that covers the same ground at every yaw.
  double inscribedRadiusAboutOrigin() const;
};

// The four corners of `rect` placed at `pose`, counter-clockwise.
std::array<Point2, 4> placedCorners(const AlignedRect& rect, const Pose2& pose);

// Convex hull (Andrew's monotone chain) of n <= 8 points, counter-clockwise, without collinear
// points; writes it to `hull` and returns its size (1 or 2 for degenerate input).
int convexHull(const Point2* points, int n, Point2* hull);

// True when the bounding box of the points and `rect`, both grown by `inflation`, do not meet:
// the separating-axis test on the rectangle's own two axes.
bool boundsApart(const Point2* points, int n, double inflation, const AlignedRect& rect);

// True unless a separating axis proves that the convex polygon (counter-clockwise) and `rect`
// (in the same frame), both grown by `inflation`, are apart. Exact for inflation 0; for
// inflation > 0 it tests a superset of the polygon grown by a disk, so it is conservative.
// Touching counts as overlapping.
bool polygonOverlapsRect(const Point2* polygon, int n, double inflation, const AlignedRect& rect);

// The same test for the convex hull of `points` when the hull's edge normals are known to be among
// `axes` (for a translated rectangle: its two axes and the normal of the displacement), without
// computing the hull. Exact under that condition; conservative otherwise.
bool hullOverlapsRectOnAxes(const Point2* points, int n, const Point2* axes, int axis_count,
                            double inflation, const AlignedRect& rect);

// Distance from p to the rectangle (0 inside).
double distanceToRect(const Point2& p, const AlignedRect& rect);

// Distance between rectangle `a` placed at `a_pose` and `b` placed at `b_pose` (0 when they touch
// or overlap). Exact: two convex polygons that are apart are closest at a corner of one of them,
// so it is the least distance of either's corners to the other, after a separating-axis test.
double rectanglesDistance(const AlignedRect& a, const Pose2& a_pose, const AlignedRect& b,
                          const Pose2& b_pose);

}  // namespace rrt_replanner
