// First contact between a rectangle moving linearly in (x, y, yaw) and a fixed rectangle: the
// heart of the continuous check.
//
// Why it never misses: over a piece of motion whose yaw changes by d, every point of the moving
// rectangle stays within R d^2 / 8 of the straight line between its two end positions (R its
// distance from the rotation centre; the interpolation error bound for a curve whose second
// derivative is at most R d^2). So the swept area lies inside the convex hull of the rectangle at
// both ends grown by that distance. For a translation (d = 0) the hull is the swept area exactly.
// A piece whose hull is apart from the obstacle is free; otherwise it is split in time, earlier
// half first, down to `time_tolerance` and `max_leaf_rotation`, where it is reported as contact.
#pragma once

#include "rrt_replanner/collision/convex_2d.h"

namespace rrt_replanner {

// The narrowphase test the sweep uses: our separating-axis test, or FCL's GJK on the hull.
using PolygonRectTest = bool (*)(const Point2* polygon, int n, double inflation, const Box2& rect);

struct SweepSettings {
  double time_tolerance{1e-3};     // s: the first contact is reported at most this early
  double max_leaf_rotation{0.02};  // rad: largest yaw change of a piece reported as contact
  double contact_epsilon{1e-6};    // m: touching within this counts as contact
  PolygonRectTest overlaps{&polygonOverlapsRect};
};

// The moving rectangle `robot` (radius: its largest distance from its frame's origin) goes from
// pose qa at time ta to qb at tb, linearly; `obstacle` is fixed, in the same frame. Returns the
// earliest time of (possible) contact, or NaN when the motion is free.
double firstContact(const Box2& robot, double robot_radius, const Pose2& qa, double ta,
                    const Pose2& qb, double tb, const Box2& obstacle,
                    const SweepSettings& settings);

}  // namespace rrt_replanner
