// Exact planar geometry for the narrowphase: placed rectangles (Box2 at a pose), convex hulls of
// their corners, and a separating-axis test. The swept area of a rectangle that translates is
// exactly the convex hull of the rectangle at both ends (doc/design.md, "The motion checker: why
// the swept check cannot miss"), so one separating-axis test of that hull is an exact continuous
// check of a translation.
#pragma once

#include <array>

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

// The four corners of `rect` placed at `pose`, counter-clockwise.
std::array<Point2, 4> placedCorners(const Box2& rect, const Pose2& pose);

// Convex hull (Andrew's monotone chain) of n <= 8 points, counter-clockwise, without collinear
// points; writes it to `hull` and returns its size (1 or 2 for degenerate input).
int convexHull(const Point2* points, int n, Point2* hull);

// True when the bounding box of the points and `rect`, both grown by `inflation`, do not meet:
// the separating-axis test on the rectangle's own two axes.
bool boundsApart(const Point2* points, int n, double inflation, const Box2& rect);

// True unless a separating axis proves that the convex polygon (counter-clockwise) and `rect`
// (in the same frame), both grown by `inflation`, are apart. Exact for inflation 0; for
// inflation > 0 it tests a superset of the polygon grown by a disk, so it is conservative.
// Touching counts as overlapping.
bool polygonOverlapsRect(const Point2* polygon, int n, double inflation, const Box2& rect);

// The same test for the convex hull of `points` when the hull's edge normals are known to be among
// `axes` (for a translated rectangle: its two axes and the normal of the displacement), without
// computing the hull. Exact under that condition; conservative otherwise.
bool hullOverlapsRectOnAxes(const Point2* points, int n, const Point2* axes, int axis_count,
                            double inflation, const Box2& rect);

// Distance between rectangle `a` placed at `a_pose` and `b` placed at `b_pose` (0 when they touch
// or overlap). Exact: two convex polygons that are apart are closest at a corner of one of them,
// so it is the least distance of either's corners to the other, after a separating-axis test.
double rectanglesDistance(const Box2& a, const Pose2& a_pose, const Box2& b, const Pose2& b_pose);

// Squared distance between the segment from a to b and `rect` (0 when they meet). Exact in the
// same way: a segment and a rectangle that are apart are closest at an end of the segment or at a
// corner of the rectangle.
double squaredSegmentDistance(const Box2& rect, const Point2& a, const Point2& b);

}  // namespace rrt_replanner
