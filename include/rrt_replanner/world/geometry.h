// Planar geometry for every layer (REP 103: x forward, y left, yaw counter-clockwise from +x):
// points, poses and the rigid transforms they stand for, rotations, and axis-aligned boxes.
//
// A Pose2 is also the rigid transform from the frame at that pose to its parent frame: apply()
// takes a point given in the frame to the parent, inFrame() takes the parent's point or pose into
// the frame, compose() chains two transforms. Transform2 is the same transform with its cosine
// and sine computed once, for code that maps many points through one pose.
#pragma once

#include <algorithm>
#include <cmath>

namespace rrt_replanner {

struct Point2 {
  double x{0.0};
  double y{0.0};
};

struct Pose2 {
  double x{0.0};
  double y{0.0};
  double yaw{0.0};
};

// Wraps an angle to [-pi, pi).
double wrapAngle(double angle);

// Signed shortest rotation from `from` to `to`, in [-pi, pi).
double shortestRotation(double from, double to);

// Length of (x, y). std::hypot guards against overflow and underflow at several times the cost;
// our coordinates are metres, far from either, and this sits in the checker's inner loops.
inline double norm(const double x, const double y) { return std::sqrt(x * x + y * y); }

// The distance in the plane between two points or poses (any mix of Point2 and Pose2).
template <class A, class B>
double planarDistance(const A& a, const B& b) {
  return norm(b.x - a.x, b.y - a.y);
}

inline bool isFinite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

// A rotation about the origin by an angle, its cosine and sine computed once.
struct Rotation2 {
  double c{1.0};
  double s{0.0};

  Rotation2() = default;
  explicit Rotation2(const double angle) : c(std::cos(angle)), s(std::sin(angle)) {}

  Point2 rotate(const Point2& p) const { return Point2{c * p.x - s * p.y, s * p.x + c * p.y}; }
  // The inverse rotation of p.
  Point2 unrotate(const Point2& p) const { return Point2{c * p.x + s * p.y, -s * p.x + c * p.y}; }
};

// The rigid transform of a pose: from the frame at the pose to its parent frame.
struct Transform2 {
  Point2 origin;
  Rotation2 rotation;

  Transform2() = default;
  explicit Transform2(const Pose2& pose) : origin{pose.x, pose.y}, rotation(pose.yaw) {}

  // p, given in the frame, in the parent frame.
  Point2 apply(const Point2& p) const {
    return Point2{origin.x + rotation.c * p.x - rotation.s * p.y,
                  origin.y + rotation.s * p.x + rotation.c * p.y};
  }
  // p, given in the parent frame, in the frame.
  Point2 applyInverse(const Point2& p) const {
    return rotation.unrotate(Point2{p.x - origin.x, p.y - origin.y});
  }
};

// p, given in the frame at `frame`, in frame's parent.
inline Point2 apply(const Pose2& frame, const Point2& p) { return Transform2(frame).apply(p); }

// The parent's point p in the frame at `frame`.
inline Point2 inFrame(const Pose2& frame, const Point2& p) {
  return Transform2(frame).applyInverse(p);
}

// The parent's pose p in the frame at `frame`; the yaw is not wrapped, so that differences of
// yaws stay signed rotations.
inline Pose2 inFrame(const Pose2& frame, const Pose2& p) {
  const Point2 local = inFrame(frame, Point2{p.x, p.y});
  return Pose2{local.x, local.y, p.yaw - frame.yaw};
}

// `a` then `b`: the pose b, given in the frame at a, in a's parent; the yaw wrapped.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const Point2 p = apply(a, Point2{b.x, b.y});
  return Pose2{p.x, p.y, wrapAngle(a.yaw + b.yaw)};
}

// The pose of a's parent frame in the frame at a: compose(a, inverse(a)) is the identity.
inline Pose2 inverse(const Pose2& a) { return inFrame(a, Pose2{}); }

// The pose `distance` ahead of p along its heading.
inline Pose2 ahead(const Pose2& p, const double distance) {
  const Point2 q = apply(p, Point2{distance, 0.0});
  return Pose2{q.x, q.y, p.yaw};
}

// A box aligned with the axes of its frame, [min_x, max_x] x [min_y, max_y]: a footprint in
// base_link, a block in its own frame, the bounds of a swept motion in the map.
struct Box2 {
  double min_x{0.0};
  double max_x{0.0};
  double min_y{0.0};
  double max_y{0.0};

  // A box centred on the origin.
  static Box2 centered(const double size_x, const double size_y) {
    return Box2{-0.5 * size_x, 0.5 * size_x, -0.5 * size_y, 0.5 * size_y};
  }
  // The box of the single point p.
  static Box2 around(const Point2& p) { return Box2{p.x, p.x, p.y, p.y}; }
  // The smallest box that holds the n >= 1 points.
  static Box2 bounding(const Point2* points, const int n) {
    Box2 box = around(points[0]);
    for (int i = 1; i < n; ++i) box = box.including(points[i]);
    return box;
  }

  double length() const { return max_x - min_x; }  // along x
  double width() const { return max_y - min_y; }   // along y

  // The same box grown by d on every side.
  Box2 grown(const double d) const { return Box2{min_x - d, max_x + d, min_y - d, max_y + d}; }
  // The smallest box that holds this one and p.
  Box2 including(const Point2& p) const {
    return Box2{std::min(min_x, p.x), std::max(max_x, p.x), std::min(min_y, p.y),
                std::max(max_y, p.y)};
  }
  // The smallest box that holds this one and `other`.
  Box2 united(const Box2& other) const {
    return Box2{std::min(min_x, other.min_x), std::max(max_x, other.max_x),
                std::min(min_y, other.min_y), std::max(max_y, other.max_y)};
  }

  // Touching counts as overlapping.
  bool overlaps(const Box2& other) const {
    return min_x <= other.max_x && other.min_x <= max_x && min_y <= other.max_y &&
           other.min_y <= max_y;
  }
  // Points on the border count as inside.
  bool contains(const Point2& p) const {
    return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y;
  }

  // Squared distance from p to the box (0 inside).
  double squaredDistanceTo(const Point2& p) const {
    const double dx = std::max({min_x - p.x, 0.0, p.x - max_x});
    const double dy = std::max({min_y - p.y, 0.0, p.y - max_y});
    return dx * dx + dy * dy;
  }
  // Distance from p to the box (0 inside).
  double distanceTo(const Point2& p) const { return std::sqrt(squaredDistanceTo(p)); }

  // Largest distance from the frame's origin to the box: the radius of the disk that a footprint
  // turns in about base_link.
  double circumradius() const {
    return std::hypot(std::max(std::abs(min_x), std::abs(max_x)),
                      std::max(std::abs(min_y), std::abs(max_y)));
  }
  // Radius of the largest disk about the frame's origin inside the box (0 when the origin is not
  // inside): the part of a footprint that covers the same ground at every yaw.
  double inscribedRadius() const { return std::max(0.0, std::min({-min_x, max_x, -min_y, max_y})); }
};

}  // namespace rrt_replanner
