// One Husky in the ODE world, built from its VehicleModel: the chassis body at its centre of mass
// with the collision shapes offset from it, and either four wheel bodies on hinges with velocity
// motors (a driven robot), or the wheels as shapes of a single kinematic body that follows a
// pose exactly (an obstacle with `drive: kinematic`).
#pragma once

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <array>

#include "rrt_replanner/sim/geom_tag.h"
#include "rrt_replanner/sim/skid_steer.h"
#include "rrt_replanner/sim/vehicle_model.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

struct PlanarTwist {
  double vx{0.0};  // world frame, m/s
  double vy{0.0};
  double wz{0.0};  // rad/s
};

class Vehicle {
 public:
  // `chassis_tag` and `wheel_tag` must outlive the vehicle (the simulation owns them).
  Vehicle(dWorldID world, dSpaceID space, const VehicleModel& model, const Pose2& start,
          bool kinematic, const GeomTag* chassis_tag, const GeomTag* wheel_tag);

  // Motor set points (rad/s, left and right side) with at most `max_torque` N m per wheel.
  void applyWheelSpeeds(const WheelSpeeds& speeds, double max_torque);
  // Kinematic vehicles: place base_link at `pose` (on the ground) moving with `twist`.
  void setKinematic(const Pose2& pose, const PlanarTwist& twist);
  // Puts the vehicle back at `pose`, at rest.
  void reset(const Pose2& pose);

  Pose2 pose() const;                  // base_link projected on the ground
  Eigen::Isometry3d basePose() const;  // base_link in 3D
  PlanarTwist twist() const;           // of base_link, world frame
  // Wheel angles and rates relative to the chassis, in VehicleModel::wheels order (0 for a
  // kinematic vehicle).
  std::array<double, 4> wheelAngles() const;
  std::array<double, 4> wheelRates() const;
  bool isFinite() const;
  bool kinematic() const { return kinematic_; }
  const VehicleModel& model() const { return model_; }

 private:
  void addWheel(dWorldID world, dSpaceID space, size_t k, const GeomTag* tag);
  void place(const Pose2& pose);

  VehicleModel model_;
  bool kinematic_;
  dBodyID chassis_{nullptr};
  std::array<dBodyID, 4> wheels_{};
  std::array<dJointID, 4> hinges_{};
};

}  // namespace rrt_replanner
