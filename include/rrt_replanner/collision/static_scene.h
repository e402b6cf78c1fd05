// Walls and blocks in an FCL broadphase (DynamicAABBTreeCollisionManager). FCL has no continuous
// broadphase, so queries pass the axis-aligned box that bounds a whole swept motion; the
// candidates it returns go to the exact narrowphase. Immutable after construction, and safe to
// query from several threads (the manager's query is const and keeps no state).
#pragma once

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

class StaticScene {
 public:
  // The world's walls and blocks.
  explicit StaticScene(const World& world);
  // The arena's walls and any boxes inside it (tests, planners that add their own obstacles).
  StaticScene(const Arena& arena, const std::vector<OrientedBox>& boxes);
  StaticScene(const StaticScene&) = delete;
  StaticScene& operator=(const StaticScene&) = delete;

  // Appends the indices of the boxes whose bounding box meets `query`.
  void candidates(const Box2& query, std::vector<int>& out) const;
  // The same boxes in the order of their indices, for questions the order does not change (is
  // there any contact, not which is first): below a few dozen boxes, a scan of the bounding
  // boxes the broadphase holds, which costs less than its tree.
  void candidatesInOrder(const Box2& query, std::vector<int>& out) const;

  const std::vector<OrientedBox>& boxes() const { return boxes_; }
  // The axis-aligned bounds of box i.
  const Box2& bounds(int i) const { return bounds_[i]; }
  const Arena& arena() const { return arena_; }

 private:
  Arena arena_;
  std::vector<OrientedBox> boxes_;
  std::vector<Box2> bounds_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;  // user data: index in boxes_
  fcl::DynamicAABBTreeCollisionManagerd manager_;
};

}  // namespace rrt_replanner
