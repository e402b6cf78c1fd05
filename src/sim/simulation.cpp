#include "rrt_replanner/sim/simulation.h"

#include <cmath>
#include <stdexcept>

#include "rrt_replanner/collision/convex_2d.h"
#include "rrt_replanner/world/urdf_robot.h"

namespace rrt_replanner {
namespace {

// Error correction and softness of the joints that set none of their own: the wheels' hinges
// (contacts set theirs, contact_model.h).
constexpr double kWorldErp = 0.5;
constexpr double kWorldCfm = 1e-6;

VehicleModel loadVehicle(const std::string& urdf) {
  return vehicleModelFromUrdf(loadUrdfRobot(urdf));
}

}  // namespace

void SimParams::validate() const {
  if (!(physics_rate >= 10.0 && std::isfinite(physics_rate))) {
    throw std::invalid_argument("physics_rate must be at least 10 Hz");
  }
  if (!(motor_torque > 0.0 && std::isfinite(motor_torque))) {
    throw std::invalid_argument("motor_torque must be positive (ODE: 0 turns the motor off)");
  }
  if (solver_iterations < 1) throw std::invalid_argument("solver_iterations must be at least 1");
  if (!(wheel_mu > 0.0)) {
    throw std::invalid_argument("wheel friction must be positive");
  }
  laser.validate();
}

Simulation::Simulation(const World& world, const SimParams& params)
    : world_(world),
      params_((params.validate(), params)),
      ode_world_(dWorldCreate()),
      ground_space_(dSimpleSpaceCreate(nullptr)),
      static_space_(dHashSpaceCreate(nullptr)),
      dynamic_space_(dHashSpaceCreate(nullptr)),
      contacts_(ode_world_.get(), params.wheel_mu),
      laser_(params.laser, {static_space_.get(), dynamic_space_.get()}, kRobot),
      drive_(1.0, 1.0, params.drive),
      odometry_(1.0, 1.0) {
  dRandSetSeed(params.seed);  // QuickStep reorders constraints with ODE's global RNG
  dWorldSetGravity(ode_world_.get(), 0, 0, -9.81);
  dWorldSetQuickStepNumIterations(ode_world_.get(), params.solver_iterations);
  dWorldSetERP(ode_world_.get(), kWorldErp);
  dWorldSetCFM(ode_world_.get(), kWorldCfm);
  dWorldSetAutoDisableFlag(ode_world_.get(), 0);
  buildStaticWorld();
  buildVehicles();
  const VehicleModel& robot = vehicles_[kRobot]->model();
  drive_ = SkidSteerDrive(robot.track(), robot.wheels[0].radius, params.drive);
  odometry_ = WheelOdometry(drive_.effectiveTrack(), robot.wheels[0].radius);
  driveObstacles(stepSize());
}

Simulation::~Simulation() = default;

void Simulation::buildStaticWorld() {
  dGeomID ground = dCreatePlane(ground_space_.get(), 0, 0, 1, 0);
  setTag(ground, tags_.add(GeomTag{kStaticWorld, "ground", true, false}));
  static_boxes_ = world_.walls();
  static_boxes_.insert(static_boxes_.end(), world_.blocks.begin(), world_.blocks.end());
  for (const OrientedBox& box : static_boxes_) {
    dGeomID geom = dCreateBox(static_space_.get(), box.size_x, box.size_y, box.height);
    dGeomSetPosition(geom, box.center.x, box.center.y, 0.5 * box.height);
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, box.center.yaw);
    dGeomSetRotation(geom, r);
    setTag(geom, tags_.add(GeomTag{kStaticWorld, box.name, false, false}));
  }
}

// The robot, then the moving obstacles, each a Vehicle whose chassis and wheels carry its name.
void Simulation::buildVehicles() {
  const auto add = [this](const std::string& urdf, const std::string& name, const Pose2& start,
                          const bool kinematic) {
    const int owner = static_cast<int>(vehicles_.size());
    vehicles_.push_back(std::make_unique<Vehicle>(ode_world_.get(), dynamic_space_.get(),
                                                  loadVehicle(urdf), start, kinematic,
                                                  tags_.add(GeomTag{owner, name, false, false}),
                                                  tags_.add(GeomTag{owner, name, false, true})));
    return vehicles_.back().get();
  };
  add(world_.robot().urdf_file, "robot", world_.robot().start, false);
  for (const MovingObstacle& obstacle : world_.moving_obstacles) {
    Vehicle* vehicle = add(obstacle.urdf_file, obstacle.name, obstacle.trajectory->pose(0.0),
                           obstacle.drive == DriveMode::kKinematic);
    drivers_.push_back(makeObstacleDriver(obstacle, *vehicle, params_.drive, params_.motor_torque));
  }
}

bool Simulation::command(const double linear, const double angular) {
  return drive_.command(linear, angular, time_);
}

void Simulation::driveObstacles(const double dt) {
  for (const auto& driver : drivers_) driver->drive(time_, dt);
}

void Simulation::step(const double dt) {
  if (!healthy_ || !(dt > 0.0 && std::isfinite(dt))) return;
  vehicles_[kRobot]->applyWheelSpeeds(drive_.update(time_, dt), params_.motor_torque);
  driveObstacles(dt);
  contacts_.collide(dynamic_space_.get(), ground_space_.get(), static_space_.get());
  dWorldQuickStep(ode_world_.get(), dt);
  time_ += dt;
  contacts_.endStep(time_);

  const std::array<double, 4> rates = vehicles_[kRobot]->wheelRates();
  odometry_.update(0.5 * (rates[0] + rates[2]), 0.5 * (rates[1] + rates[3]), dt);
  for (const auto& vehicle : vehicles_) healthy_ = healthy_ && vehicle->isFinite();
}

void Simulation::advance(const double seconds) {
  const long steps = std::lround(seconds * params_.physics_rate);
  for (long i = 0; i < steps && healthy_; ++i) step();
}

void Simulation::reset() {
  time_ = 0.0;
  healthy_ = true;
  drive_.stop();
  drive_.update(0.0, 1e9);  // ramps back to zero at once
  odometry_.reset();
  contacts_.collisions().reset();
  vehicles_[kRobot]->reset(world_.robot().start);
  vehicles_[kRobot]->applyWheelSpeeds(WheelSpeeds{}, params_.motor_torque);
  for (const auto& driver : drivers_) driver->reset();
  driveObstacles(stepSize());
  dRandSetSeed(params_.seed);
}

Pose2 Simulation::robotPose() const { return vehicles_[kRobot]->pose(); }
PlanarTwist Simulation::robotTwist() const { return vehicles_[kRobot]->twist(); }
std::array<double, 4> Simulation::wheelAngles() const { return vehicles_[kRobot]->wheelAngles(); }
std::array<double, 4> Simulation::wheelRates() const { return vehicles_[kRobot]->wheelRates(); }
const std::array<const char*, 4>& Simulation::wheelJoints() const { return huskyWheelJoints(); }

Eigen::Isometry3d Simulation::laserInBase() const {
  const auto& laser = vehicles_[kRobot]->model().laser;
  return laser ? *laser : Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.2));
}

std::vector<float> Simulation::scan() {
  return laser_.scan(vehicles_[kRobot]->basePose() * laserInBase());
}

std::vector<ObstacleState> Simulation::obstacles() const {
  std::vector<ObstacleState> out;
  for (size_t i = 0; i < world_.moving_obstacles.size(); ++i) {
    out.push_back(ObstacleState{world_.moving_obstacles[i].name, vehicles_[i + 1]->pose(),
                                vehicles_[i + 1]->twist()});
  }
  return out;
}

ObstacleClearance Simulation::clearance() const {
  const Box2& robot = world_.robot().footprint;
  const Pose2 pose = robotPose();
  ObstacleClearance nearest;
  const auto consider = [&](const std::string& name, const Box2& rect, const Pose2& at) {
    const double distance = rectanglesDistance(robot, pose, rect, at);
    if (distance < nearest.distance) nearest = ObstacleClearance{distance, name};
  };
  for (const OrientedBox& box : static_boxes_) {
    consider(box.name, Box2::centered(box.size_x, box.size_y), box.center);
  }
  for (size_t i = 0; i < world_.moving_obstacles.size(); ++i) {
    const MovingObstacle& obstacle = world_.moving_obstacles[i];
    consider(obstacle.name, obstacle.footprint, vehicles_[i + 1]->pose());
  }
  return nearest;
}

}  // namespace rrt_replanner
