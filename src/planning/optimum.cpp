#include "rrt_replanner/planning/optimum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace rrt_replanner {
namespace {

constexpr int kArcSegments = 8;  // per rounded corner
constexpr double kEpsilon = 1e-9;

using Polygon = std::vector<Point2>;  // convex, counter-clockwise

// The box grown by `radius` with rounded corners, as a convex polygon inside or outside the arcs.
Polygon inflatedBox(const OrientedBox& box, const double radius, const ArcApproximation arcs) {
  const double hx = 0.5 * box.size_x, hy = 0.5 * box.size_y;
  const Transform2 placement(box.center);
  const Point2 corners[4] = {{hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
  Polygon polygon;
  for (int k = 0; k < 4; ++k) {
    const double first = -M_PI / 2 + k * M_PI / 2;  // outward normal of the edge before the corner
    const int count = arcs == ArcApproximation::kInside ? kArcSegments + 1 : kArcSegments;
    for (int i = 0; i < count; ++i) {
      double angle, r;
      if (arcs == ArcApproximation::kInside) {  // points on the arc: chords lie inside it
        angle = first + i * (M_PI / 2) / kArcSegments;
        r = radius;
      } else {  // crossings of consecutive tangents: the polygon contains the arc
        angle = first + (i + 0.5) * (M_PI / 2) / kArcSegments;
        r = radius / std::cos(M_PI / 4 / kArcSegments);
      }
      polygon.push_back(placement.apply(
          Point2{corners[k].x + r * std::cos(angle), corners[k].y + r * std::sin(angle)}));
    }
  }
  return polygon;
}

bool strictlyInside(const Polygon& polygon, const Point2& p) {
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    const double nx = b.y - a.y, ny = a.x - b.x, length = std::hypot(nx, ny);
    if (length == 0.0) continue;
    if ((nx * (p.x - a.x) + ny * (p.y - a.y)) / length >= -kEpsilon) return false;
  }
  return true;
}

// Whether the segment p0-p1 enters the polygon's interior (Cyrus-Beck clipping against the
// polygon shrunk by kEpsilon, so that running along an edge or touching a vertex is allowed).
bool entersInterior(const Polygon& polygon, const Point2& p0, const Point2& p1) {
  double t_enter = 0.0, t_exit = 1.0;
  const double dx = p1.x - p0.x, dy = p1.y - p0.y;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    double nx = b.y - a.y, ny = a.x - b.x;
    const double length = std::hypot(nx, ny);
    if (length == 0.0) continue;
    nx /= length, ny /= length;
    const double num = nx * (p0.x - a.x) + ny * (p0.y - a.y) + kEpsilon;
    const double den = nx * dx + ny * dy;
    if (std::abs(den) < 1e-15) {
      if (num >= 0.0) return false;
      continue;
    }
    const double t = -num / den;
    if (den < 0.0) {
      t_enter = std::max(t_enter, t);
    } else {
      t_exit = std::min(t_exit, t);
    }
    if (t_enter >= t_exit) return false;
  }
  return t_enter < t_exit;
}

}  // namespace

DiskPath shortestDiskPath(const Arena& arena, const std::vector<OrientedBox>& blocks,
                          const Point2& start, const Point2& goal, const double radius,
                          const ArcApproximation arcs) {
  std::vector<Polygon> obstacles;
  for (const OrientedBox& block : blocks) obstacles.push_back(inflatedBox(block, radius, arcs));
  const double hx = 0.5 * arena.size_x - radius, hy = 0.5 * arena.size_y - radius;
  const auto free = [&](const Point2& p) {
    if (std::abs(p.x - arena.center.x) > hx + kEpsilon ||
        std::abs(p.y - arena.center.y) > hy + kEpsilon) {
      return false;
    }
    for (const Polygon& polygon : obstacles) {
      if (strictlyInside(polygon, p)) return false;
    }
    return true;
  };
  DiskPath result;
  if (!free(start) || !free(goal)) return result;

  std::vector<Point2> nodes{start, goal};
  for (const Polygon& polygon : obstacles) {
    for (const Point2& p : polygon) {
      if (free(p)) nodes.push_back(p);
    }
  }
  const auto visible = [&](const Point2& a, const Point2& b) {
    for (const Polygon& polygon : obstacles) {
      if (entersInterior(polygon, a, b)) return false;
    }
    return true;  // the shrunk arena is convex: both ends inside, the whole segment is
  };

  // Dijkstra from the start (node 0) to the goal (node 1), edges computed on demand.
  const size_t n = nodes.size();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<int> previous(n, -1);
  std::vector<bool> done(n, false);
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[0] = 0.0;
  queue.emplace(0.0, 0);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = true;
    if (u == 1) break;
    for (size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double candidate = d + planarDistance(nodes[u], nodes[v]);
      if (candidate >= distance[v] || !visible(nodes[u], nodes[v])) continue;
      distance[v] = candidate;
      previous[v] = static_cast<int>(u);
      queue.emplace(candidate, v);
    }
  }
  if (!done[1]) return result;
  result.found = true;
  result.length = distance[1];
  for (int v = 1; v >= 0; v = previous[v]) result.points.push_back(nodes[v]);
  std::reverse(result.points.begin(), result.points.end());
  return result;
}

bool goalProvablyUnreachable(const World& world, const Footprint& footprint, const Point2& start,
                             const Point2& goal) {
  const bool centred = std::abs(footprint.min_x + footprint.max_x) < 1e-9 &&
                       std::abs(footprint.min_y + footprint.max_y) < 1e-9;
  if (!centred) return false;
  const double radius = 0.5 * footprint.width();
  const auto fits = [&](const Point2& p) {
    return shortestDiskPath(world.arena, world.blocks, p, p, radius, ArcApproximation::kInside)
        .found;
  };
  // Where the disk does not fit at all, nothing is proven about the rectangle's turns there.
  if (!fits(start) || !fits(goal)) return false;
  return !shortestDiskPath(world.arena, world.blocks, start, goal, radius,
                           ArcApproximation::kInside)
              .found;
}

OptimumReference optimumReference(const World& world, const Footprint& footprint,
                                  const Point2& start, const Point2& goal,
                                  const double goal_tolerance) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  OptimumReference reference;
  const DiskPath lower = shortestDiskPath(world.arena, world.blocks, start, goal,
                                          0.5 * footprint.width(), ArcApproximation::kInside);
  reference.lower_bound = lower.found ? std::max(0.0, lower.length - goal_tolerance) : kNan;
  reference.achievable_path = shortestDiskPath(
      world.arena, world.blocks, start, goal, footprint.circumradius(), ArcApproximation::kOutside);
  reference.achievable = reference.achievable_path.found
                             ? std::max(0.0, reference.achievable_path.length - goal_tolerance)
                             : kNan;
  return reference;
}

}  // namespace rrt_replanner
