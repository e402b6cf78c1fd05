#include "rrt_replanner/collision/fcl_hull.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>

#include <memory>
#include <vector>

namespace rrt_replanner {

bool fclHullOverlapsRect(const Point2* polygon, const int n, const double inflation,
                         const Box2& rect) {
  // A prism of height 1 over the polygon, and the rectangle as a box of the same height.
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (int i = 0; i < n; ++i) vertices->emplace_back(polygon[i].x, polygon[i].y, 0.0);
  for (int i = 0; i < n; ++i) vertices->emplace_back(polygon[i].x, polygon[i].y, 1.0);
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // bottom, seen from below: clockwise from above
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(n);  // top
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  for (int i = 0; i < n; ++i) {  // sides
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  const fcl::Convexd prism(vertices, n + 2, faces);

  const fcl::Boxd box(rect.max_x - rect.min_x + 2.0 * inflation,
                      rect.max_y - rect.min_y + 2.0 * inflation, 1.0);
  fcl::Transform3d box_pose = fcl::Transform3d::Identity();
  box_pose.translation() =
      fcl::Vector3d(0.5 * (rect.min_x + rect.max_x), 0.5 * (rect.min_y + rect.max_y), 0.5);

  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::CollisionResultd result;
  fcl::collide(&prism, fcl::Transform3d::Identity(), &box, box_pose, request, result);
  return result.isCollision();
}

}  // namespace rrt_replanner
