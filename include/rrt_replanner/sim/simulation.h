// The simulation core (no ROS): an ODE world with the arena's walls and blocks, the robots
// (driven Huskies, each a DrivenRobot with its own drive, odometry and laser), and the moving
// obstacles (Huskies that their ObstacleDrivers keep on their exact pose(t)). One explicit step:
// apply the drives, drive the obstacles, collide (ContactModel), then integrate with QuickStep,
// and empty the contact group (after Gazebo's ODEPhysics and flatland's World::Update).
// Deterministic: ODE's RNG is seeded, one thread.
//
// The robots are World::robots in order; `robot` below indexes them and is 0 (the first) by
// default, which is all a single-robot world has. Each robot's laser and clearance see the other
// robots, and each logs its own collisions, with the other robots too.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rrt_replanner/sim/contact_model.h"
#include "rrt_replanner/sim/driven_robot.h"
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

// Ground truth: how far a robot's footprint is from the nearest obstacle's (walls, blocks, moving
// obstacles and the other robots, as planar rectangles: the footprints the world file's URDFs
// give, at the poses the simulation has now).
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

  std::size_t robotCount() const { return robots_.size(); }
  // A (v, w) command for a robot at the current sim time. False (ignored) when not finite.
  bool command(std::size_t robot, double linear, double angular);
  bool command(double linear, double angular) { return command(0, linear, angular); }
  void step() { step(stepSize()); }  // one physics step of 1 / physics_rate seconds
  void step(double dt);              // one step of dt seconds (ignored unless positive, finite)
  void advance(double seconds);      // whole steps until `seconds` more have passed
  void reset();                      // back to time 0 and the start poses

  double time() const { return time_; }
  double stepSize() const { return 1.0 / params_.physics_rate; }
  Pose2 robotPose(std::size_t robot = 0) const;  // ground truth, map frame
  PlanarTwist robotTwist(std::size_t robot = 0) const;
  const WheelOdometry& odometry(std::size_t robot = 0) const;
  std::array<double, 4> wheelAngles(std::size_t robot = 0) const;
  std::array<double, 4> wheelRates(std::size_t robot = 0) const;
  const std::array<const char*, 4>& wheelJoints() const;

  // One laser scan of a robot now: ranges in rays' order (range_max + 1 when nothing is hit).
  std::vector<float> scan(std::size_t robot = 0);
  const LaserParams& laser() const { return params_.laser; }
  Eigen::Isometry3d laserInBase(std::size_t robot = 0) const;

  std::vector<ObstacleState> obstacles() const;  // the moving obstacles
  ObstacleClearance clearance(std::size_t robot = 0) const;
  // Collision events since the last call: a robot starting to touch anything but the ground.
  std::vector<CollisionEvent> takeCollisionEvents(std::size_t robot = 0) {
    return contacts_.collisions(static_cast<int>(robot)).takeEvents();
  }
  bool healthy() const { return healthy_; }  // false once a NaN was seen (state then frozen)
  const World& world() const { return world_; }

 private:
  void buildStaticWorld();
  void buildVehicles();
  void driveObstacles(double dt);
  // The moving obstacle `i`'s vehicle (they follow the robots').
  const Vehicle& obstacleVehicle(std::size_t i) const { return *vehicles_[robots_.size() + i]; }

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
  std::vector<std::unique_ptr<Vehicle>> vehicles_;        // the robots', then the moving obstacles'
  std::vector<std::unique_ptr<DrivenRobot>> robots_;      // one per World::robots entry
  std::vector<std::unique_ptr<ObstacleDriver>> drivers_;  // one per moving obstacle
  double time_{0.0};
  bool healthy_{true};
};

}  // namespace rrt_replanner
