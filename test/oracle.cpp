#include "oracle.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rrt_replanner::oracle {
namespace {

std::array<std::array<double, 2>, 4> corners(const PlacedRect& r) {
  const double c = std::cos(r.pose.yaw), s = std::sin(r.pose.yaw);
  std::array<std::array<double, 2>, 4> out{};
  const double xs[4] = {r.rect.min_x, r.rect.max_x, r.rect.max_x, r.rect.min_x};
  const double ys[4] = {r.rect.min_y, r.rect.min_y, r.rect.max_y, r.rect.max_y};
  for (int i = 0; i < 4; ++i) {
    out[i] = {r.pose.x + c * xs[i] - s * ys[i], r.pose.y + s * xs[i] + c * ys[i]};
  }
  return out;
}

double angleBetween(double from, double to) {
  double d = std::fmod(to - from, 2.0 * M_PI);
  if (d >= M_PI) d -= 2.0 * M_PI;
  if (d < -M_PI) d += 2.0 * M_PI;
  return d;
}

struct Timed {
  double t0, t1;
  Pose2 a, b;
};

// The robot's phases, computed without the package's EdgeMotion.
std::vector<Timed> phasesOf(const Edge& e) {
  const double dx = e.to.x - e.from.x, dy = e.to.y - e.from.y;
  const double length = std::sqrt(dx * dx + dy * dy);
  std::vector<Timed> steps;
  double r1 = 0.0, r2 = 0.0, heading = e.from.yaw;
  if (length > 1e-9) {
    heading = std::atan2(dy, dx);
    r1 = angleBetween(e.from.yaw, heading);
    r2 = angleBetween(heading, e.to.yaw);
  } else {
    r1 = angleBetween(e.from.yaw, e.to.yaw);
  }
  const double d1 = std::abs(r1) / e.angular_speed,
               d2 = length > 1e-9 ? length / e.linear_speed : 0;
  const double d3 = std::abs(r2) / e.angular_speed;
  const double natural = d1 + d2 + d3;
  const double t1 = e.t1 >= 0.0 ? e.t1 : e.t0 + natural;
  if (natural <= 0.0) return {Timed{e.t0, t1, e.from, e.from}};
  const double k = (t1 - e.t0) / natural;
  const Pose2 p1{e.from.x, e.from.y, e.from.yaw + r1};
  const Pose2 p2{e.to.x, e.to.y, p1.yaw};
  const Pose2 p3{e.to.x, e.to.y, p2.yaw + r2};
  steps.push_back(Timed{e.t0, e.t0 + k * d1, e.from, p1});
  steps.push_back(Timed{e.t0 + k * d1, e.t0 + k * (d1 + d2), p1, p2});
  steps.push_back(Timed{e.t0 + k * (d1 + d2), t1, p2, p3});
  return steps;
}

Pose2 lerp(const Pose2& a, const Pose2& b, double f) {
  return Pose2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.yaw + f * (b.yaw - a.yaw)};
}

PlacedRect placed(const Footprint& f, const Pose2& p, double grow) {
  return PlacedRect{p, f.grown(grow)};
}

bool outside(const PlacedRect& r, const Arena& arena) {
  for (const auto& p : corners(r)) {
    if (std::abs(p[0] - arena.center.x) > 0.5 * arena.size_x ||
        std::abs(p[1] - arena.center.y) > 0.5 * arena.size_y) {
      return true;
    }
  }
  return false;
}

}  // namespace

bool rectanglesOverlap(const PlacedRect& a, const PlacedRect& b) {
  const auto ca = corners(a), cb = corners(b);
  for (const PlacedRect* r : {&a, &b}) {
    for (int k = 0; k < 2; ++k) {
      const double angle = r->pose.yaw + k * M_PI / 2.0;
      const double ux = std::cos(angle), uy = std::sin(angle);
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (int i = 0; i < 4; ++i) {
        const double pa = ca[i][0] * ux + ca[i][1] * uy, pb = cb[i][0] * ux + cb[i][1] * uy;
        amin = std::min(amin, pa), amax = std::max(amax, pa);
        bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

namespace {

std::vector<std::array<double, 2>> boundaryPoints(const PlacedRect& r, const double spacing) {
  const auto c = corners(r);
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 4; ++i) {
    const auto& p = c[i];
    const auto& q = c[(i + 1) % 4];
    const double length = std::hypot(q[0] - p[0], q[1] - p[1]);
    const int n = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int k = 0; k < n; ++k) {
      const double f = static_cast<double>(k) / n;
      points.push_back({p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])});
    }
  }
  return points;
}

}  // namespace

double rectanglesDistance(const PlacedRect& a, const PlacedRect& b, const double spacing) {
  if (rectanglesOverlap(a, b)) return 0.0;
  const auto pa = boundaryPoints(a, spacing), pb = boundaryPoints(b, spacing);
  double best = 1e300;  // squared
  for (const auto& p : pa) {
    for (const auto& q : pb) {
      best = std::min(best, (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]));
    }
  }
  return std::sqrt(best);
}

std::vector<Obstacle> obstaclesOf(const World& world, bool with_moving) {
  std::vector<Obstacle> out;
  std::vector<OrientedBox> boxes = world.walls();
  boxes.insert(boxes.end(), world.blocks.begin(), world.blocks.end());
  for (const OrientedBox& b : boxes) {
    out.push_back(Obstacle{b.name, Footprint::centered(b.size_x, b.size_y), nullptr, b.center});
  }
  if (with_moving) {
    for (const MovingObstacle& m : world.moving_obstacles) {
      out.push_back(Obstacle{m.name, m.footprint, m.trajectory, Pose2{}});
    }
  }
  return out;
}

Result check(const Edge& edge, const Footprint& robot_footprint, const double margin,
             const std::vector<Obstacle>& obstacles, const Arena& arena, const double resolution,
             const double grow) {
  const Footprint robot = robot_footprint.inflated(margin);
  const std::vector<Timed> phases = phasesOf(edge);
  const double radius = robot.circumradius() + grow;
  Result result;
  if (outside(placed(robot, phases.front().a, 0.0), arena)) return Result{true, edge.t0, "arena"};

  for (const Timed& phase : phases) {
    const double span = phase.t1 - phase.t0;
    const double distance = std::hypot(phase.b.x - phase.a.x, phase.b.y - phase.a.y);
    const double rotation = std::abs(phase.b.yaw - phase.a.yaw);
    const double speed = span > 0 ? (distance + radius * rotation) / span : 0.0;
    const double obstacle_speed = 1.0;  // m/s, bounds the worlds' obstacles and their corners
    const double dt = span > 0 ? resolution / (speed + obstacle_speed) : 1.0;
    const int samples = std::max(1, static_cast<int>(std::ceil(span / dt)));
    for (int i = 0; i <= samples; ++i) {
      const double f = static_cast<double>(i) / samples;
      const double t = phase.t0 + f * span;
      const PlacedRect r = placed(robot, lerp(phase.a, phase.b, f), grow);
      for (const Obstacle& o : obstacles) {
        std::vector<Pose2> poses;
        if (o.trajectory) {
          const Pose2 now = o.trajectory->pose(t);
          poses.push_back(now);
          // A heading jump within the last sample step: the headings in between, at that instant.
          const Pose2 before = o.trajectory->pose(t - dt);
          const double turn = angleBetween(before.yaw, now.yaw);
          if (std::abs(turn) > 1e-9 && i > 0) {
            for (int k = 1; k < 64; ++k) {
              poses.push_back(Pose2{now.x, now.y, before.yaw + turn * k / 64.0});
            }
          }
        } else {
          poses.push_back(o.fixed);
        }
        for (const Pose2& p : poses) {
          if (std::hypot(p.x - r.pose.x, p.y - r.pose.y) >
              radius + o.footprint.circumradius() + 1e-9) {
            continue;
          }
          if (rectanglesOverlap(r, placed(o.footprint, p, 0.0))) return Result{true, t, o.name};
        }
      }
    }
  }
  if (outside(placed(robot, phases.back().b, 0.0), arena)) {
    return Result{true, phases.back().t1, "arena"};
  }
  return result;
}

}  // namespace rrt_replanner::oracle
