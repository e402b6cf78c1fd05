#include "rrt_replanner/collision/edge_motion.h"

#include <cmath>
#include <stdexcept>

namespace rrt_replanner {
namespace {

// Below these the robot is considered not to translate or rotate.
constexpr double kMinDistance = 1e-9;
constexpr double kMinRotation = 1e-9;

struct Shape {
  double first_rotation{0.0};  // signed
  double distance{0.0};
  double heading{0.0};
  double last_rotation{0.0};  // signed
};

Shape shapeOf(const Pose2& from, const Pose2& to) {
  Shape shape;
  shape.distance = norm(to.x - from.x, to.y - from.y);
  if (shape.distance > kMinDistance) {
    shape.heading = std::atan2(to.y - from.y, to.x - from.x);
    shape.first_rotation = shortestRotation(from.yaw, shape.heading);
    shape.last_rotation = shortestRotation(shape.heading, to.yaw);
  } else {
    shape.distance = 0.0;
    shape.heading = from.yaw;
    shape.first_rotation = shortestRotation(from.yaw, to.yaw);
  }
  if (std::abs(shape.first_rotation) <= kMinRotation) shape.first_rotation = 0.0;
  if (std::abs(shape.last_rotation) <= kMinRotation) shape.last_rotation = 0.0;
  return shape;
}

double durationOf(const Shape& s, const EdgeTiming& timing) {
  return (std::abs(s.first_rotation) + std::abs(s.last_rotation)) / timing.angular_speed +
         s.distance / timing.linear_speed;
}

}  // namespace

Pose2 MotionPhase::at(const double t) const {
  const double span = t_end - t_begin;
  const double f = span > 0.0 ? std::min(std::max((t - t_begin) / span, 0.0), 1.0) : 1.0;
  return Pose2{begin.x + f * (end.x - begin.x), begin.y + f * (end.y - begin.y),
               begin.yaw + f * (end.yaw - begin.yaw)};
}

double EdgeMotion::naturalDuration(const Pose2& from, const Pose2& to, const EdgeTiming& timing) {
  return durationOf(shapeOf(from, to), timing);
}

EdgeMotion::EdgeMotion(const Pose2& from, const Pose2& to, const double t0,
                       const EdgeTiming& timing) {
  build(from, to, t0, std::nullopt, timing);
}

EdgeMotion::EdgeMotion(const Pose2& from, const Pose2& to, const double t0, const double t1,
                       const EdgeTiming& timing) {
  if (!(t1 >= t0)) throw std::invalid_argument("edge ends (t1) before it starts (t0)");
  build(from, to, t0, t1, timing);
}

EdgeMotion EdgeMotion::straight(const Pose2& from, const double distance, const double t0,
                                const double t1) {
  if (!(t1 > t0)) throw std::invalid_argument("a straight motion needs t1 > t0");
  EdgeMotion motion;
  motion.phases_[0] = MotionPhase{t0, t1, from, ahead(from, distance)};
  motion.count_ = 1;
  return motion;
}

void EdgeMotion::build(const Pose2& from, const Pose2& to, const double t0,
                       const std::optional<double> t1_given, const EdgeTiming& timing) {
  const Shape shape = shapeOf(from, to);
  const double natural = durationOf(shape, timing);
  const double t1 = t1_given ? *t1_given : t0 + natural;
  if (natural == 0.0) {  // waiting in place over [t0, t1]
    phases_[0] = MotionPhase{t0, t1, from, from};
    count_ = 1;
    return;
  }
  if (!(t1 > t0)) throw std::invalid_argument("a moving edge needs t1 > t0");
  const double scale = (t1 - t0) / natural;
  count_ = 0;
  double t = t0;
  Pose2 pose = from;
  const auto add = [&](const Pose2& end, const double duration) {
    const double t_end = t + duration * scale;
    phases_[count_++] = MotionPhase{t, t_end, pose, end};
    t = t_end;
    pose = end;
  };
  if (shape.first_rotation != 0.0) {
    add(Pose2{from.x, from.y, from.yaw + shape.first_rotation},
        std::abs(shape.first_rotation) / timing.angular_speed);
  }
  if (shape.distance > 0.0) {
    add(Pose2{to.x, to.y, pose.yaw}, shape.distance / timing.linear_speed);
  }
  if (shape.last_rotation != 0.0) {
    add(Pose2{to.x, to.y, pose.yaw + shape.last_rotation},
        std::abs(shape.last_rotation) / timing.angular_speed);
  }
  phases_[count_ - 1].t_end = t1;  // exactly, whatever rounding the scaled durations had
}

Pose2 EdgeMotion::at(const double t) const {
  for (int i = 0; i < count_; ++i) {
    if (t <= phases_[i].t_end) return phases_[i].at(t);
  }
  return phases_[count_ - 1].at(t);
}

}  // namespace rrt_replanner
