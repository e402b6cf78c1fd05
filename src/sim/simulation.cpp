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
      contacts_(ode_world_.get(), params.wheel_mu, static_cast<int>(world.robots.size())) {
  dRandSetSeed(params.seed);  // QuickStep reorders constraints with ODE's global RNG
  dWorldSetGravity(ode_world_.get(), 0, 0, -9.81);
  dWorldSetQuickStepNumIterations(ode_world_.get(), params.solver_iterations);
  dWorldSetERP(ode_world_.get(), kWorldErp);
  dWorldSetCFM(ode_world_.get(), kWorldCfm);
  dWorldSetAutoDisableFlag(ode_world_.get(), 0);
  buildStaticWorld();
  buildVehicles();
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

// The robots, then the moving obstacles, each a Vehicle whose chassis and wheels carry its name.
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
  for (const RobotSpec& spec : world_.robots) {
    const int owner = static_cast<int>(vehicles_.size());
    Vehicle* vehicle = add(spec.urdf_file, spec.name, spec.start, false);
    robots_.push_back(std::make_unique<DrivenRobot>(
        *vehicle, owner, params_.laser, params_.drive,
        std::vector<dSpaceID>{static_space_.get(), dynamic_space_.get()}));
  }
  for (const MovingObstacle& obstacle : world_.moving_obstacles) {
    Vehicle* vehicle = add(obstacle.urdf_file, obstacle.name, obstacle.trajectory->pose(0.0),
                           obstacle.drive == DriveMode::kKinematic);
    drivers_.push_back(makeObstacleDriver(obstacle, *vehicle, params_.drive, params_.motor_torque));
  }
}

bool Simulation::command(const std::size_t robot, const double linear, const double angular) {
  return robots_.at(robot)->command(linear, angular, time_);
}

void Simulation::driveObstacles(const double dt) {
  for (const auto& driver : drivers_) driver->drive(time_, dt);
}

void Simulation::step(const double dt) {
  if (!healthy_ || !(dt > 0.0 && std::isfinite(dt))) return;
  for (const auto& robot : robots_) robot->applyDrive(time_, dt, params_.motor_torque);
  driveObstacles(dt);
  contacts_.collide(dynamic_space_.get(), ground_space_.get(), static_space_.get());
  dWorldQuickStep(ode_world_.get(), dt);
  time_ += dt;
  contacts_.endStep(time_);

  for (const auto& robot : robots_) robot->updateOdometry(dt);
  for (const auto& vehicle : vehicles_) healthy_ = healthy_ && vehicle->isFinite();
}

void Simulation::advance(const double seconds) {
  const long steps = std::lround(seconds * params_.physics_rate);
  for (long i = 0; i < steps && healthy_; ++i) step();
}

void Simulation::reset() {
  time_ = 0.0;
  healthy_ = true;
  contacts_.resetCollisions();
  for (size_t i = 0; i < robots_.size(); ++i) {
    robots_[i]->reset(world_.robots[i].start, params_.motor_torque);
  }
  for (const auto& driver : drivers_) driver->reset();
  driveObstacles(stepSize());
  dRandSetSeed(params_.seed);
}

Pose2 Simulation::robotPose(const std::size_t robot) const {
  return robots_.at(robot)->vehicle().pose();
}
PlanarTwist Simulation::robotTwist(const std::size_t robot) const {
  return robots_.at(robot)->vehicle().twist();
}
const WheelOdometry& Simulation::odometry(const std::size_t robot) const {
  return robots_.at(robot)->odometry();
}
std::array<double, 4> Simulation::wheelAngles(const std::size_t robot) const {
  return robots_.at(robot)->vehicle().wheelAngles();
}
std::array<double, 4> Simulation::wheelRates(const std::size_t robot) const {
  return robots_.at(robot)->vehicle().wheelRates();
}
const std::array<const char*, 4>& Simulation::wheelJoints() const { return huskyWheelJoints(); }

Eigen::Isometry3d Simulation::laserInBase(const std::size_t robot) const {
  return robots_.at(robot)->laserInBase();
}

std::vector<float> Simulation::scan(const std::size_t robot) { return robots_.at(robot)->scan(); }

std::vector<ObstacleState> Simulation::obstacles() const {
  std::vector<ObstacleState> out;
  for (size_t i = 0; i < world_.moving_obstacles.size(); ++i) {
    out.push_back(ObstacleState{world_.moving_obstacles[i].name, obstacleVehicle(i).pose(),
                                obstacleVehicle(i).twist()});
  }
  return out;
}

ObstacleClearance Simulation::clearance(const std::size_t robot) const {
  const Box2& footprint = world_.robots.at(robot).footprint;
  const Pose2 pose = robotPose(robot);
  ObstacleClearance nearest;
  const auto consider = [&](const std::string& name, const Box2& rect, const Pose2& at) {
    const double distance = rectanglesDistance(footprint, pose, rect, at);
    if (distance < nearest.distance) nearest = ObstacleClearance{distance, name};
  };
  for (const OrientedBox& box : static_boxes_) {
    consider(box.name, Box2::centered(box.size_x, box.size_y), box.center);
  }
  for (size_t i = 0; i < world_.moving_obstacles.size(); ++i) {
    const MovingObstacle& obstacle = world_.moving_obstacles[i];
    consider(obstacle.name, obstacle.footprint, obstacleVehicle(i).pose());
  }
  for (size_t i = 0; i < robots_.size(); ++i) {
    const RobotSpec& other = world_.robots[i];
    if (i != robot) consider(other.name, other.footprint, robotPose(i));
  }
  return nearest;
}

}  // namespace rrt_replanner
