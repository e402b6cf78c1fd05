#include "rrt_replanner/sim/vehicle.h"

#include <cmath>

namespace rrt_replanner {
namespace {

void toOde(const Eigen::Matrix3d& m, dMatrix3 out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[4 * r + c] = m(r, c);
    out[4 * r + 3] = 0.0;
  }
}

Eigen::Matrix3d yawMatrix(const double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// A geom for a URDF shape on `body`, offset so that it sits at `pose_in_body`.
dGeomID addShape(dSpaceID space, dBodyID body, const UrdfShape& shape,
                 const Eigen::Isometry3d& pose_in_body, const GeomTag* tag) {
  dGeomID geom = nullptr;
  switch (shape.type) {
    case UrdfShape::Type::kBox:
      geom = dCreateBox(space, shape.size.x(), shape.size.y(), shape.size.z());
      break;
    case UrdfShape::Type::kCylinder:  // both ODE's and URDF's cylinders lie along their own z
      geom = dCreateCylinder(space, shape.size.x(), shape.size.y());
      break;
    case UrdfShape::Type::kSphere:
      geom = dCreateSphere(space, shape.size.x());
      break;
  }
  dGeomSetBody(geom, body);
  const Eigen::Vector3d p = pose_in_body.translation();
  dGeomSetOffsetPosition(geom, p.x(), p.y(), p.z());
  dMatrix3 r;
  toOde(pose_in_body.linear(), r);
  dGeomSetOffsetRotation(geom, r);
  setTag(geom, tag);
  return geom;
}

dMass massOf(const double mass, const Eigen::Matrix3d& inertia) {
  dMass m;
  dMassSetParameters(&m, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1),
                     inertia(0, 2), inertia(1, 2));
  return m;
}

// The wheel's tyre: a cylinder about the wheel's axis, y (URDF's and ODE's cylinders lie along
// their own z), at `center`.
UrdfShape tyre(const WheelSpec& wheel, const Eigen::Vector3d& center) {
  UrdfShape shape;
  shape.type = UrdfShape::Type::kCylinder;
  shape.size = Eigen::Vector3d(wheel.radius, wheel.width, 0.0);
  shape.pose = Eigen::Translation3d(center) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  return shape;
}

}  // namespace

Vehicle::Vehicle(dWorldID world, dSpaceID space, const VehicleModel& model, const Pose2& start,
                 const bool kinematic, const GeomTag* chassis_tag, const GeomTag* wheel_tag)
    : model_(model), kinematic_(kinematic) {
  // The chassis body sits at the centre of mass (dBodySetMass requires it), its axes those of
  // base_link; geoms are offset by their pose relative to the centre of mass.
  chassis_ = dBodyCreate(world);
  const dMass mass = massOf(model.chassis_mass, model.chassis_inertia);
  dBodySetMass(chassis_, &mass);
  const Eigen::Isometry3d base_in_body(Eigen::Translation3d(-model.chassis_com));
  for (const UrdfShape& shape : model.chassis_shapes) {
    addShape(space, chassis_, shape, base_in_body * shape.pose, chassis_tag);
  }
  if (kinematic) {
    dBodySetKinematic(chassis_);
    // The wheels ride along as shapes of the one kinematic body.
    for (const WheelSpec& wheel : model.wheels) {
      const UrdfShape shape = tyre(wheel, wheel.center);
      addShape(space, chassis_, shape, base_in_body * shape.pose, chassis_tag);
    }
  } else {
    for (size_t k = 0; k < 4; ++k) addWheel(world, space, k, wheel_tag);
  }
  place(start);
}

void Vehicle::addWheel(dWorldID world, dSpaceID space, const size_t k, const GeomTag* tag) {
  const WheelSpec& wheel = model_.wheels[k];
  wheels_[k] = dBodyCreate(world);
  const dMass mass = massOf(wheel.mass, wheel.inertia);
  dBodySetMass(wheels_[k], &mass);
  const UrdfShape shape = tyre(wheel, Eigen::Vector3d::Zero());
  addShape(space, wheels_[k], shape, shape.pose, tag);
  // Attached as (wheel, chassis): the hinge rate is the wheel's relative to the chassis, positive
  // about the URDF axis (doc/design.md, "Simulator").
  hinges_[k] = dJointCreateHinge(world, nullptr);
  dJointAttach(hinges_[k], wheels_[k], chassis_);
}

void Vehicle::place(const Pose2& pose) {
  const Eigen::Isometry3d base = Eigen::Translation3d(pose.x, pose.y, model_.baseHeight()) *
                                 Eigen::Isometry3d(yawMatrix(pose.yaw));
  const Eigen::Vector3d com = base * model_.chassis_com;
  dBodySetPosition(chassis_, com.x(), com.y(), com.z());
  dMatrix3 r;
  toOde(base.linear(), r);
  dBodySetRotation(chassis_, r);
  dBodySetLinearVel(chassis_, 0, 0, 0);
  dBodySetAngularVel(chassis_, 0, 0, 0);
  if (kinematic_) return;
  for (size_t k = 0; k < 4; ++k) {
    const Eigen::Vector3d c = base * model_.wheels[k].center;
    dBodySetPosition(wheels_[k], c.x(), c.y(), c.z());
    dBodySetRotation(wheels_[k], r);
    dBodySetLinearVel(wheels_[k], 0, 0, 0);
    dBodySetAngularVel(wheels_[k], 0, 0, 0);
    dJointSetHingeAnchor(hinges_[k], c.x(), c.y(), c.z());
    const Eigen::Vector3d axis = base.linear() * model_.wheels[k].axis;
    dJointSetHingeAxis(hinges_[k], axis.x(), axis.y(), axis.z());
  }
}

void Vehicle::reset(const Pose2& pose) { place(pose); }

void Vehicle::applyWheelSpeeds(const WheelSpeeds& speeds, const double max_torque) {
  if (kinematic_) return;
  for (size_t k = 0; k < 4; ++k) {
    dJointSetHingeParam(hinges_[k], dParamVel, model_.wheels[k].left ? speeds.left : speeds.right);
    dJointSetHingeParam(hinges_[k], dParamFMax, max_torque);
  }
}

void Vehicle::setKinematic(const Pose2& pose, const PlanarTwist& twist) {
  place(pose);
  // The body's origin is the centre of mass: its velocity includes w x (com - base).
  const Eigen::Vector3d offset = yawMatrix(pose.yaw) * model_.chassis_com;
  dBodySetLinearVel(chassis_, twist.vx - twist.wz * offset.y(), twist.vy + twist.wz * offset.x(),
                    0.0);
  dBodySetAngularVel(chassis_, 0.0, 0.0, twist.wz);
}

Eigen::Isometry3d Vehicle::basePose() const {
  const dReal* p = dBodyGetPosition(chassis_);
  const dReal* r = dBodyGetRotation(chassis_);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rotation(i, j) = r[4 * i + j];
  }
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.linear() = rotation;
  body.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return body * Eigen::Translation3d(-model_.chassis_com);
}

Pose2 Vehicle::pose() const {
  const Eigen::Isometry3d base = basePose();
  const Eigen::Vector3d x_axis = base.linear().col(0);
  return Pose2{base.translation().x(), base.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

PlanarTwist Vehicle::twist() const {
  const Eigen::Isometry3d base = basePose();
  const Eigen::Vector3d p = base.translation();
  dVector3 v;
  dBodyGetPointVel(chassis_, p.x(), p.y(), p.z(), v);
  const dReal* w = dBodyGetAngularVel(chassis_);
  return PlanarTwist{v[0], v[1], w[2]};
}

std::array<double, 4> Vehicle::wheelAngles() const {
  std::array<double, 4> angles{};
  if (!kinematic_) {
    for (size_t k = 0; k < 4; ++k) angles[k] = dJointGetHingeAngle(hinges_[k]);
  }
  return angles;
}

std::array<double, 4> Vehicle::wheelRates() const {
  std::array<double, 4> rates{};
  if (!kinematic_) {
    for (size_t k = 0; k < 4; ++k) rates[k] = dJointGetHingeAngleRate(hinges_[k]);
  }
  return rates;
}

bool Vehicle::isFinite() const {
  const auto finite = [](dBodyID body) {
    const dReal* p = dBodyGetPosition(body);
    const dReal* v = dBodyGetLinearVel(body);
    const dReal* w = dBodyGetAngularVel(body);
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(p[i]) || !std::isfinite(v[i]) || !std::isfinite(w[i])) return false;
    }
    return true;
  };
  if (!finite(chassis_)) return false;
  if (!kinematic_) {
    for (dBodyID wheel : wheels_) {
      if (!finite(wheel)) return false;
    }
  }
  return true;
}

}  // namespace rrt_replanner
