#include "rrt_replanner/sim/contact_model.h"

#include <Eigen/Geometry>

#include "rrt_replanner/sim/geom_tag.h"

namespace rrt_replanner {
namespace {

// The direction in which a wheel's contact slides over the floor, or rolls when it does not.
Eigen::Vector3d frictionDirection(dBodyID wheel, const dContactGeom& geom) {
  const dReal* p = geom.pos;
  dVector3 v;
  dBodyGetPointVel(wheel, p[0], p[1], p[2], v);
  const Eigen::Vector3d normal(geom.normal[0], geom.normal[1], geom.normal[2]);
  Eigen::Vector3d slip(v[0], v[1], v[2]);
  slip -= slip.dot(normal) * normal;
  if (slip.norm() > 1e-6) return slip.normalized();
  const dReal* r = dBodyGetRotation(wheel);
  Eigen::Vector3d direction = Eigen::Vector3d(r[1], r[5], r[9]).cross(normal);  // axis x normal
  if (direction.norm() < 1e-9) direction = Eigen::Vector3d::UnitX();
  return direction.normalized();
}

}  // namespace

void CollisionLog::touch(const std::string& obstacle, const Point2& where) {
  touching_.emplace(obstacle, where);
}

void CollisionLog::endStep(const double time) {
  for (const auto& [name, where] : touching_) {
    if (touched_.count(name) == 0) events_.push_back(CollisionEvent{time, name, where});
  }
  touched_.swap(touching_);
  touching_.clear();
}

std::vector<CollisionEvent> CollisionLog::takeEvents() {
  std::vector<CollisionEvent> out;
  out.swap(events_);
  return out;
}

void CollisionLog::reset() {
  touching_.clear();
  touched_.clear();
  events_.clear();
}

ContactModel::ContactModel(dWorldID world, const double wheel_mu, const int robots)
    : world_(world),
      wheel_mu_(wheel_mu),
      joints_(dJointGroupCreate(0)),
      collisions_(static_cast<size_t>(robots)) {
  dWorldSetContactSurfaceLayer(world_, kSurfaceLayer);
}

void ContactModel::collide(dSpaceID dynamic, dSpaceID ground, dSpaceID fixed) {
  dSpaceCollide(dynamic, this, &ContactModel::nearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(dynamic), reinterpret_cast<dGeomID>(ground), this,
                 &ContactModel::nearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(dynamic), reinterpret_cast<dGeomID>(fixed), this,
                 &ContactModel::nearCallback);
}

void ContactModel::endStep(const double time) {
  dJointGroupEmpty(joints_.get());
  for (CollisionLog& log : collisions_) log.endStep(time);
}

void ContactModel::resetCollisions() {
  for (CollisionLog& log : collisions_) log.reset();
}

void ContactModel::logTouch(const GeomTag& robot_side, const GeomTag& other, const Point2& where) {
  const bool robot =
      robot_side.owner >= 0 && robot_side.owner < static_cast<int>(collisions_.size());
  if (robot && !other.ground) collisions_[robot_side.owner].touch(other.name, where);
}

void ContactModel::nearCallback(void* data, dGeomID a, dGeomID b) {
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, data, &ContactModel::nearCallback);
    return;
  }
  static_cast<ContactModel*>(data)->contact(a, b);
}

void ContactModel::contact(dGeomID a, dGeomID b) {
  const GeomTag* ta = tagOf(a);
  const GeomTag* tb = tagOf(b);
  if (ta == nullptr || tb == nullptr) return;
  if (ta->owner != kStaticWorld && ta->owner == tb->owner) return;  // a vehicle's own parts
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  const bool dynamic_a = ba != nullptr && !dBodyIsKinematic(ba);
  const bool dynamic_b = bb != nullptr && !dBodyIsKinematic(bb);
  if (!dynamic_a && !dynamic_b) return;  // nothing to push: static or kinematic on both sides

  dContact contacts[kMaxContacts];
  const int n = dCollide(a, b, kMaxContacts, &contacts[0].geom, sizeof(dContact));
  if (n == 0) return;

  // Two robots that touch each log the other.
  const Point2 where{contacts[0].geom.pos[0], contacts[0].geom.pos[1]};
  logTouch(*ta, *tb, where);
  logTouch(*tb, *ta, where);

  const bool wheel_on_ground = (ta->wheel && tb->ground) || (tb->wheel && ta->ground);
  dBodyID wheel = wheel_on_ground ? (ta->wheel ? ba : bb) : nullptr;
  for (int i = 0; i < n; ++i) {
    setSurface(contacts[i], wheel);
    dJointID joint = dJointCreateContact(world_, joints_.get(), &contacts[i]);
    dJointAttach(joint, ba, bb);  // a static geom has no body: attached to the world
  }
}

// `wheel_on_ground`: the wheel's body when the contact is a tyre on the floor, else nullptr.
void ContactModel::setSurface(dContact& contact, dBodyID wheel_on_ground) const {
  dSurfaceParameters& s = contact.surface;
  s.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
  s.soft_cfm = kSoftCfm;
  s.soft_erp = kSoftErp;
  if (wheel_on_ground == nullptr) {
    s.mu = kChassisMu;
    return;
  }
  // The friction box aligned with the slip is Coulomb's cone for a sliding contact, which is
  // what skid steering is: the wheels slide sideways when turning.
  const Eigen::Vector3d direction = frictionDirection(wheel_on_ground, contact.geom);
  s.mode |= dContactMu2 | dContactFDir1;
  contact.fdir1[0] = direction.x();
  contact.fdir1[1] = direction.y();
  contact.fdir1[2] = direction.z();
  s.mu = wheel_mu_;
  s.mu2 = wheel_mu_;
}

}  // namespace rrt_replanner
