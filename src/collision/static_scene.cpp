#include "rrt_replanner/collision/static_scene.h"

#include <algorithm>
#include <cmath>

namespace rrt_replanner {
namespace {

// A collision object whose bounding box is set directly: the broadphase only reads the query's
// bounding box, and building a geometry per query would cost more than the query itself.
class AabbQuery : public fcl::CollisionObjectd {
 public:
  AabbQuery() : fcl::CollisionObjectd(std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0)) {}
  void setBounds(const Box2& box) { aabb = queryBounds(box); }

  // The planar query as the broadphase sees it: through every height.
  static fcl::AABBd queryBounds(const Box2& box) {
    return fcl::AABBd(fcl::Vector3d(box.min_x, box.min_y, -1.0),
                      fcl::Vector3d(box.max_x, box.max_y, 1.0));
  }
};

// Below this many boxes a scan of their bounding boxes costs less than the broadphase's tree.
constexpr size_t kScanBelow = 48;

struct CandidateList {
  std::vector<int>* out;
};

bool collectCandidate(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* list = static_cast<CandidateList*>(data);
  // One of the two is the query (no user data); the other carries its box index.
  void* index = a->getUserData() != nullptr ? a->getUserData() : b->getUserData();
  list->out->push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(index)) - 1);
  return false;  // keep going: we want every candidate
}

}  // namespace

StaticScene::StaticScene(const World& world) : StaticScene(world.arena, world.blocks) {}

StaticScene::StaticScene(const Arena& arena, const std::vector<OrientedBox>& boxes)
    : arena_(arena), boxes_(arena.walls()) {
  boxes_.insert(boxes_.end(), boxes.begin(), boxes.end());
  std::vector<fcl::CollisionObjectd*> raw;
  for (size_t i = 0; i < boxes_.size(); ++i) {
    const OrientedBox& box = boxes_[i];
    bounds_.push_back(box.bounds());
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = fcl::Vector3d(box.center.x, box.center.y, 0.5 * box.height);
    pose.linear() = fcl::AngleAxisd(box.center.yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
    objects_.push_back(std::make_unique<fcl::CollisionObjectd>(
        std::make_shared<fcl::Boxd>(box.size_x, box.size_y, box.height), pose));
    // Index + 1, so that no box has null user data.
    objects_.back()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i + 1)));
    raw.push_back(objects_.back().get());
  }
  manager_.registerObjects(raw);
  manager_.setup();
}

void StaticScene::candidates(const Box2& query, std::vector<int>& out) const {
  if (boxes_.empty()) return;
  // One query object per thread, made once: constructing a CollisionObject writes to its geometry
  // (computeLocalAABB) and costs more than the query.
  thread_local AabbQuery object;
  object.setBounds(query);
  CandidateList list{&out};
  manager_.collide(&object, &list, collectCandidate);
}

void StaticScene::candidatesInOrder(const Box2& query, std::vector<int>& out) const {
  const size_t first = out.size();
  if (boxes_.size() >= kScanBelow) {
    candidates(query, out);
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
    return;
  }
  // The broadphase's tree holds each object's bounding box and tests overlap with the query's
  // (fcl::AABB::overlap): the same boxes, tested the same way.
  const fcl::AABBd bounds = AabbQuery::queryBounds(query);
  for (size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i]->getAABB().overlap(bounds)) out.push_back(static_cast<int>(i));
  }
}

}  // namespace rrt_replanner
