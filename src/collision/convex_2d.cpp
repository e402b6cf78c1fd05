#include "rrt_replanner/collision/convex_2d.h"

#include <algorithm>
#include <cmath>

namespace rrt_replanner {
namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Squared distance from p to the segment from a to b.
double squaredDistanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length_squared = dx * dx + dy * dy;
  const double along =
      length_squared > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length_squared : 0.0;
  const double f = std::clamp(along, 0.0, 1.0);
  const double ex = a.x + f * dx - p.x, ey = a.y + f * dy - p.y;
  return ex * ex + ey * ey;
}

// Whether the segment from a to b meets `rect` (Liang and Barsky's clipping of the segment by the
// rectangle's four sides; touching counts).
bool segmentMeets(const Box2& rect, const Point2& a, const Point2& b) {
  double enter = 0.0, leave = 1.0;
  const auto clip = [&](const double towards, const double room) {
    if (towards == 0.0) return room >= 0.0;  // parallel to the side: inside it or not
    const double f = room / towards;
    if (towards < 0.0) {
      enter = std::max(enter, f);
    } else {
      leave = std::min(leave, f);
    }
    return enter <= leave;
  };
  const double dx = b.x - a.x, dy = b.y - a.y;
  return clip(-dx, a.x - rect.min_x) && clip(dx, rect.max_x - a.x) && clip(-dy, a.y - rect.min_y) &&
         clip(dy, rect.max_y - a.y);
}

}  // namespace

std::array<Point2, 4> placedCorners(const Box2& rect, const Pose2& pose) {
  const Transform2 placement(pose);
  return {placement.apply({rect.min_x, rect.min_y}), placement.apply({rect.max_x, rect.min_y}),
          placement.apply({rect.max_x, rect.max_y}), placement.apply({rect.min_x, rect.max_y})};
}

int convexHull(const Point2* points, const int count, Point2* hull) {
  const int n = std::clamp(count, 0, 8);
  std::array<Point2, 8> sorted{};
  std::copy(points, points + n, sorted.begin());
  std::sort(sorted.begin(), sorted.begin() + n, [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  if (n < 3) {
    std::copy(sorted.begin(), sorted.begin() + n, hull);
    return n;
  }
  std::array<Point2, 17> chain{};
  int k = 0;
  for (int i = 0; i < n; ++i) {  // lower hull
    while (k >= 2 && cross(chain[k - 2], chain[k - 1], sorted[i]) <= 0.0) --k;
    chain[k++] = sorted[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {  // upper hull
    while (k >= lower && cross(chain[k - 2], chain[k - 1], sorted[i]) <= 0.0) --k;
    chain[k++] = sorted[i];
  }
  const int size = k - 1;  // the last point repeats the first
  std::copy(chain.begin(), chain.begin() + size, hull);
  return size;
}

bool boundsApart(const Point2* points, const int n, const double inflation, const Box2& rect) {
  const Box2 bounds = Box2::bounding(points, n);
  return bounds.min_x > rect.max_x + inflation || bounds.max_x < rect.min_x - inflation ||
         bounds.min_y > rect.max_y + inflation || bounds.max_y < rect.min_y - inflation;
}

bool polygonOverlapsRect(const Point2* polygon, const int n, const double inflation,
                         const Box2& rect) {
  if (boundsApart(polygon, n, inflation, rect)) return false;  // the rectangle's axes
  if (n < 3)
    return true;  // a point or a segment: its normals are covered by the box test
                  // only approximately, which errs on the side of overlapping
  // Outward normals of the polygon's edges (counter-clockwise: normal of a->b is (dy, -dx)).
  for (int i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    const double nx = b.y - a.y;
    const double ny = a.x - b.x;
    const double polygon_max = nx * a.x + ny * a.y;
    const double rect_min =
        nx * (nx > 0.0 ? rect.min_x : rect.max_x) + ny * (ny > 0.0 ? rect.min_y : rect.max_y);
    if (rect_min > polygon_max + inflation * norm(nx, ny)) return false;
  }
  return true;
}

bool hullOverlapsRectOnAxes(const Point2* points, const int n, const Point2* axes,
                            const int axis_count, const double inflation, const Box2& rect) {
  if (boundsApart(points, n, inflation, rect)) return false;
  for (int k = 0; k < axis_count; ++k) {
    const Point2& a = axes[k];
    double lo = a.x * points[0].x + a.y * points[0].y, hi = lo;
    for (int i = 1; i < n; ++i) {
      const double p = a.x * points[i].x + a.y * points[i].y;
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
    const double rect_lo =
        a.x * (a.x > 0.0 ? rect.min_x : rect.max_x) + a.y * (a.y > 0.0 ? rect.min_y : rect.max_y);
    const double rect_hi =
        a.x * (a.x > 0.0 ? rect.max_x : rect.min_x) + a.y * (a.y > 0.0 ? rect.max_y : rect.min_y);
    const double pad = inflation * norm(a.x, a.y);
    if (rect_lo > hi + pad || rect_hi < lo - pad) return false;
  }
  return true;
}

double rectanglesDistance(const Box2& a, const Pose2& a_pose, const Box2& b, const Pose2& b_pose) {
  const auto b_in_a = placedCorners(b, inFrame(a_pose, b_pose));
  if (polygonOverlapsRect(b_in_a.data(), 4, 0.0, a)) return 0.0;
  const auto a_in_b = placedCorners(a, inFrame(b_pose, a_pose));
  double distance = a.distanceTo(b_in_a[0]);
  for (int i = 0; i < 4; ++i) {
    distance = std::min({distance, a.distanceTo(b_in_a[i]), b.distanceTo(a_in_b[i])});
  }
  return distance;
}

double squaredSegmentDistance(const Box2& rect, const Point2& a, const Point2& b) {
  if (segmentMeets(rect, a, b)) return 0.0;
  double squared = std::min(rect.squaredDistanceTo(a), rect.squaredDistanceTo(b));
  for (const Point2& corner : {Point2{rect.min_x, rect.min_y}, Point2{rect.max_x, rect.min_y},
                               Point2{rect.max_x, rect.max_y}, Point2{rect.min_x, rect.max_y}}) {
    squared = std::min(squared, squaredDistanceToSegment(corner, a, b));
  }
  return squared;
}

}  // namespace rrt_replanner
