// The simulation core (no ROS): an ODE world with the arena's walls and blocks, the robot (a
// driven Husky), the moving obstacles (Huskies following their exact pose(t)), and a planar laser
// of ray geoms. One explicit step: apply the drive, move the kinematic obstacles, collide, then
// integrate with QuickStep, and empty the contact group (after Gazebo's ODEPhysics and
// flatland's World::Update). Deterministic: ODE's RNG is seeded, one thread.
//
// Contact model, chosen so that a skid-steer Husky drives straight and turns in place as the real
// one does: tyre to floor is Coulomb friction, mu = 1.0, scaled by the normal force
// (dContactApprox1). ODE's friction is a box, two directions limited separately; a box aligned
// with the wheel (rolling, lateral) makes skid steering bang-bang: below a lateral/rolling ratio
// of about 1.1 the wheels barely skid (the robot turns 1.55 times too fast through the 1.875
// effective track), above it the robot cannot turn at all. Aligning the box with the direction
// each contact slides turns it into the cone for sliding contacts; then a turn in place settles
// where the friction torques balance, and the 1.875 multiplier gives the commanded rate within
// 1-6 % at 240 and 1000 Hz, as an analysis with point contacts predicts (4 %). Softness
// (CFM 1e-5, ERP 0.5) keeps QuickStep well conditioned with strong motors.
#pragma once

#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rrt_replanner/sim/ode_handles.h"
#include "rrt_replanner/sim/skid_steer.h"
#include "rrt_replanner/sim/vehicle.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

struct LaserParams {
  int rays{720};
  double fov{1.5 * M_PI};  // 270 degrees, centred on the laser's x axis
  double range_min{0.05};  // m
  double range_max{30.0};  // m
  double rate{20.0};       // Hz (the node's and the episode's scan period)

  double angleMin() const { return -0.5 * fov; }
  double angleIncrement() const { return rays > 1 ? fov / (rays - 1) : 0.0; }
  void validate() const;  // throws std::invalid_argument naming the parameter
};

struct SimParams {
  double physics_rate{1000.0};  // Hz
  LaserParams laser;
  DriveLimits drive;
  unsigned long seed{0};
  double motor_torque{40.0};  // N m per wheel
  int solver_iterations{30};
  double wheel_mu{1.0};  // Coulomb friction of the tyres on the floor (see the class comment)
  void validate() const;
};

struct CollisionEvent {
  double time{0.0};
  std::string obstacle;
  Point2 position;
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
  const LaserParams& laser() const { return params_.laser; }
  Eigen::Isometry3d laserInBase() const;

  std::vector<ObstacleState> obstacles() const;
  ObstacleClearance clearance() const;
  // Collision events since the last call: the robot starting to touch anything but the ground.
  std::vector<CollisionEvent> takeCollisionEvents();
  bool healthy() const { return healthy_; }  // false once a NaN was seen (state then frozen)
  const World& world() const { return world_; }

 private:
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void contact(dGeomID a, dGeomID b);
  void moveObstacles(double dt);
  const GeomTag* tag(const std::string& name, int owner, bool ground, bool wheel);

  World world_;
  std::vector<OrientedBox> static_boxes_;  // walls, then blocks
  SimParams params_;
  OdeLibrary library_;
  OdeWorld ode_world_;
  OdeSpace ground_space_;  // the floor alone: the laser's horizontal rays never test it
  OdeSpace static_space_;
  OdeSpace dynamic_space_;
  OdeSpace ray_space_;
  OdeJointGroup contacts_;
  std::deque<GeomTag> tags_;                        // stable addresses for geoms' data
  std::vector<std::unique_ptr<Vehicle>> vehicles_;  // [0] the robot, then moving obstacles
  std::vector<dGeomID> rays_;
  std::vector<float> ranges_;  // scratch for the ray callback
  SkidSteerDrive drive_;
  std::vector<SkidSteerDrive> obstacle_drives_;  // for `drive: wheels` obstacles
  WheelOdometry odometry_;
  double time_{0.0};
  bool healthy_{true};
  std::map<std::string, Point2> touching_;  // what the robot touches in this step, and where
  std::map<std::string, Point2> touched_;   // ... and in the previous one
  std::vector<CollisionEvent> events_;
};

}  // namespace rrt_replanner
