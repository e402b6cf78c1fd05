// The simulation core (no ROS): an ODE world with the arena's walls and blocks, the robot (a
// driven Husky), the moving obstacles (Huskies that their ObstacleDrivers keep on their exact
// pose(t)), and the robot's Laser. One explicit step: apply the drive, drive the obstacles,
// collide (ContactModel), then integrate with QuickStep, and empty the contact group (after
// Gazebo's ODEPhysics and flatland's World::Update). Deterministic: ODE's RNG is seeded, one
// thread.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rrt_replanner/sim/contact_model.h"
#include "rrt_replanner/sim/geom_tag.h"
#include "rrt_replanner/sim/laser.h"
#include "rrt_replanner/sim/obstacle_driver.h"
#include "rrt_replanner/sim/ode_handles.h"
#include "rrt_replanner/sim/skid_steer.h"
#include "rrt_replanner/sim/vehicle.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

struct SimParams {
  double physics_rate{1000.0};  // Hz
  LaserParams laser;
  DriveLimits drive;
  unsigned long seed{0};
  double motor_torque{40.0};  // N m per wheel
  int solver_iterations{30};
  double wheel_mu{1.0};  // Coulomb friction of the tyres on the floor (contact_model.h)
  void validate() const;
};

// Ground truth: how far the robot's footprint is from the nearest obstacle's (walls, blocks and
// moving obstacles, as planar rectangles: the footprints the world file's URDFs give, at the
// poses the simulation has now).
struct ObstacleClearance {
  double distance{std::numeric_limits<double>::infinity()};  // m; 0 when touching or overlapping
  std::string obstacle;                                      // its name in the world file
};

struct ObstacleState {
  std::string name;
  Pose2 pose;
  PlanarTwist twist;
};

class Simulation {
 public:
  // Throws std::runtime_error with a one-line reason for a URDF the simulator cannot build, and
  // std::invalid_argument for bad parameters.
  Simulation(const World& world, const SimParams& params);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // A (v, w) command for the robot at the current sim time. False (ignored) when not finite.
  bool command(double linear, double angular);
  void step() { step(stepSize()); }  // one physics step of 1 / physics_rate seconds
  void step(double dt);              // one step of dt seconds (ignored unless positive, finite)
  void advance(double seconds);      // whole steps until `seconds` more have passed
  void reset();                      // back to time 0 and the start poses

  double time() const { return time_; }
  double stepSize() const { return 1.0 / params_.physics_rate; }
  Pose2 robotPose() const;  // ground truth, map frame
  PlanarTwist robotTwist() const;
  const WheelOdometry& odometry() const { return odometry_; }
  std::array<double, 4> wheelAngles() const;
  std::array<double, 4> wheelRates() const;
  const std::array<const char*, 4>& wheelJoints() const;

  // One laser scan now: ranges in rays' order (range_max + 1 when nothing is hit).
  std::vector<float> scan();
  const LaserParams& laser() const { return laser_.params(); }
  Eigen::Isometry3d laserInBase() const;

  std::vector<ObstacleState> obstacles() const;
  ObstacleClearance clearance() const;
  // Collision events since the last call: the robot starting to touch anything but the ground.
  std::vector<CollisionEvent> takeCollisionEvents() { return contacts_.collisions().takeEvents(); }
  bool healthy() const { return healthy_; }  // false once a NaN was seen (state then frozen)
  const World& world() const { return world_; }

 private:
  void buildStaticWorld();
  void buildVehicles();
  void driveObstacles(double dt);

  World world_;
  std::vector<OrientedBox> static_boxes_;  // walls, then blocks
  SimParams params_;
  // ODE's handles before everything that lives in them: members are destroyed in reverse order.
  OdeLibrary library_;
  OdeWorld ode_world_;
  OdeSpace ground_space_;  // the floor alone: the laser's horizontal rays never test it
  OdeSpace static_space_;
  OdeSpace dynamic_space_;
  GeomTags tags_;
  ContactModel contacts_;
  std::vector<std::unique_ptr<Vehicle>> vehicles_;  // [kRobot] the robot, then moving obstacles
  std::vector<std::unique_ptr<ObstacleDriver>> drivers_;  // one per moving obstacle
  Laser laser_;
  SkidSteerDrive drive_;
  WheelOdometry odometry_;
  double time_{0.0};
  bool healthy_{true};
};

}  // namespace rrt_replanner
