#include "rrt_replanner/sim/simulation.h"

#include <cmath>
#include <stdexcept>

#include "rrt_replanner/collision/convex_2d.h"
#include "rrt_replanner/world/urdf_robot.h"

namespace rrt_replanner {
namespace {

constexpr int kMaxContacts = 8;

VehicleModel loadVehicle(const std::string& urdf) {
  return vehicleModelFromUrdf(loadUrdfRobot(urdf));
}

}  // namespace

void LaserParams::validate() const {
  if (rays < 1) throw std::invalid_argument("laser rays must be at least 1");
  if (!(fov > 0.0 && fov <= 2.0 * M_PI))
    throw std::invalid_argument("laser fov must be in (0, 2 pi]");
  if (!(range_min >= 0.0 && range_max > range_min && std::isfinite(range_max))) {
    throw std::invalid_argument("laser range_max must be finite and above range_min >= 0");
  }
  if (!(rate > 0.0 && std::isfinite(rate)))
    throw std::invalid_argument("laser rate must be positive");
}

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

const GeomTag* Simulation::tag(const std::string& name, const int owner, const bool ground,
                               const bool wheel) {
  tags_.push_back(GeomTag{owner, name, ground, wheel});
  return &tags_.back();
}

Simulation::Simulation(const World& world, const SimParams& params)
    : world_(world),
      params_((params.validate(), params)),
      ode_world_(dWorldCreate()),
      ground_space_(dSimpleSpaceCreate(nullptr)),
      static_space_(dHashSpaceCreate(nullptr)),
      dynamic_space_(dHashSpaceCreate(nullptr)),
      ray_space_(dSimpleSpaceCreate(nullptr)),
      contacts_(dJointGroupCreate(0)),
      drive_(1.0, 1.0, params.drive),
      odometry_(1.0, 1.0) {
  dRandSetSeed(params.seed);  // QuickStep reorders constraints with ODE's global RNG
  dWorldSetGravity(ode_world_.get(), 0, 0, -9.81);
  dWorldSetQuickStepNumIterations(ode_world_.get(), params.solver_iterations);
  dWorldSetERP(ode_world_.get(), 0.5);
  dWorldSetCFM(ode_world_.get(), 1e-6);
  dWorldSetContactSurfaceLayer(ode_world_.get(), 1e-4);
  dWorldSetAutoDisableFlag(ode_world_.get(), 0);

  // The static world: ground, walls, blocks.
  dGeomID ground = dCreatePlane(ground_space_.get(), 0, 0, 1, 0);
  dGeomSetData(ground, const_cast<GeomTag*>(tag("ground", -1, true, false)));
  static_boxes_ = world.walls();
  static_boxes_.insert(static_boxes_.end(), world.blocks.begin(), world.blocks.end());
  for (const OrientedBox& box : static_boxes_) {
    dGeomID geom = dCreateBox(static_space_.get(), box.size_x, box.size_y, box.height);
    dGeomSetPosition(geom, box.center.x, box.center.y, 0.5 * box.height);
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, box.center.yaw);
    dGeomSetRotation(geom, r);
    dGeomSetData(geom, const_cast<GeomTag*>(tag(box.name, -1, false, false)));
  }

  // The robot, then the moving obstacles.
  const VehicleModel robot = loadVehicle(world.robot.urdf_file);
  vehicles_.push_back(std::make_unique<Vehicle>(
      ode_world_.get(), dynamic_space_.get(), robot, world.robot.start, false,
      tag("robot", 0, false, false), tag("robot", 0, false, true)));
  for (const MovingObstacle& obstacle : world.moving_obstacles) {
    const int owner = static_cast<int>(vehicles_.size());
    const bool kinematic = obstacle.drive == DriveMode::kKinematic;
    vehicles_.push_back(std::make_unique<Vehicle>(
        ode_world_.get(), dynamic_space_.get(), loadVehicle(obstacle.urdf_file),
        obstacle.trajectory->pose(0.0), kinematic, tag(obstacle.name, owner, false, false),
        tag(obstacle.name, owner, false, true)));
  }

  drive_ = SkidSteerDrive(robot.track(), robot.wheels[0].radius, params.drive);
  for (size_t i = 1; i < vehicles_.size(); ++i) {
    const VehicleModel& m = vehicles_[i]->model();
    obstacle_drives_.emplace_back(m.track(), m.wheels[0].radius, params.drive);
  }
  odometry_ = WheelOdometry(drive_.effectiveTrack(), robot.wheels[0].radius);

  // The laser's rays, in their own space: never collided with the world for contacts.
  for (int i = 0; i < params_.laser.rays; ++i) {
    dGeomID ray = dCreateRay(ray_space_.get(), params_.laser.range_max);
    dGeomSetData(ray, reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
    rays_.push_back(ray);
  }
  moveObstacles(stepSize());
}

Simulation::~Simulation() = default;

bool Simulation::command(const double linear, const double angular) {
  return drive_.command(linear, angular, time_);
}

void Simulation::moveObstacles(const double dt) {
  for (size_t i = 0; i < world_.moving_obstacles.size(); ++i) {
    const Trajectory& trajectory = *world_.moving_obstacles[i].trajectory;
    const Pose2 now = trajectory.pose(time_);
    const Pose2 next = trajectory.pose(time_ + dt);
    if (!vehicles_[i + 1]->kinematic()) {
      // `drive: wheels`: the obstacle's own motors track pose(t), as the report's Huskies did.
      // Speed along the path plus corrections of the along-track, cross-track and heading
      // errors; at a corner it turns on the spot (heading error first), then catches up.
      const Pose2 q = vehicles_[i + 1]->pose();
      const double c = std::cos(q.yaw), s = std::sin(q.yaw);
      const double ex = c * (now.x - q.x) + s * (now.y - q.y);
      const double ey = -s * (now.x - q.x) + c * (now.y - q.y);
      const double heading_error = shortestRotation(q.yaw, now.yaw);
      const double vx = (next.x - now.x) / dt, vy = (next.y - now.y) / dt;
      const double along = c * vx + s * vy;  // negative on a patrol's way back
      const double direction = along >= 0.0 ? 1.0 : -1.0;
      const double alignment = std::max(0.0, std::cos(heading_error));
      const double linear = alignment * (along + 1.5 * ex);
      const double angular = 3.0 * heading_error + 2.0 * direction * ey;
      SkidSteerDrive& drive = obstacle_drives_[i];
      drive.command(linear, angular, time_);
      vehicles_[i + 1]->applyWheelSpeeds(drive.update(time_, dt), params_.motor_torque);
      continue;
    }
    // Heading jumps at the path's corners happen between steps: no spin in the velocity.
    vehicles_[i + 1]->setKinematic(now,
                                   PlanarTwist{(next.x - now.x) / dt, (next.y - now.y) / dt, 0.0});
  }
}

void Simulation::nearCallback(void* data, dGeomID a, dGeomID b) {
  auto* sim = static_cast<Simulation*>(data);
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, data, &Simulation::nearCallback);
    return;
  }
  sim->contact(a, b);
}

void Simulation::contact(dGeomID a, dGeomID b) {
  const auto* ta = static_cast<const GeomTag*>(dGeomGetData(a));
  const auto* tb = static_cast<const GeomTag*>(dGeomGetData(b));
  if (ta == nullptr || tb == nullptr) return;
  if (ta->owner >= 0 && ta->owner == tb->owner) return;  // a vehicle's own parts
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  const bool dynamic_a = ba != nullptr && !dBodyIsKinematic(ba);
  const bool dynamic_b = bb != nullptr && !dBodyIsKinematic(bb);
  if (!dynamic_a && !dynamic_b) return;  // nothing to push: static or kinematic on both sides

  dContact contacts[kMaxContacts];
  const int n = dCollide(a, b, kMaxContacts, &contacts[0].geom, sizeof(dContact));
  if (n == 0) return;

  // The robot touching anything but the ground is a collision event.
  const GeomTag* robot_side = ta->owner == 0 ? ta : (tb->owner == 0 ? tb : nullptr);
  const GeomTag* other = robot_side == ta ? tb : ta;
  if (robot_side != nullptr && !other->ground) {
    touching_.emplace(other->name, Point2{contacts[0].geom.pos[0], contacts[0].geom.pos[1]});
  }

  const bool wheel_on_ground = (ta->wheel && tb->ground) || (tb->wheel && ta->ground);
  dBodyID wheel_body = ta->wheel ? ba : bb;
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contacts[i].surface;
    s.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
    s.soft_cfm = 1e-5;
    s.soft_erp = 0.5;
    if (wheel_on_ground) {
      // ODE's friction is a box (two directions, each limited on its own), not Coulomb's cone.
      // Aligning the box with the direction the wheel slides makes it the cone for a sliding
      // contact, which is what skid steering is: the wheels slide sideways when turning.
      const dReal* p = contacts[i].geom.pos;
      dVector3 v;
      dBodyGetPointVel(wheel_body, p[0], p[1], p[2], v);
      const Eigen::Vector3d normal(contacts[i].geom.normal[0], contacts[i].geom.normal[1],
                                   contacts[i].geom.normal[2]);
      Eigen::Vector3d slip(v[0], v[1], v[2]);
      slip -= slip.dot(normal) * normal;
      Eigen::Vector3d direction;
      if (slip.norm() > 1e-6) {
        direction = slip.normalized();
      } else {  // rolling without slip: along the rolling direction
        const dReal* r = dBodyGetRotation(wheel_body);
        direction = Eigen::Vector3d(r[1], r[5], r[9]).cross(normal);  // wheel axis x normal
        if (direction.norm() < 1e-9) direction = Eigen::Vector3d::UnitX();
        direction.normalize();
      }
      s.mode |= dContactMu2 | dContactFDir1;
      contacts[i].fdir1[0] = direction.x();
      contacts[i].fdir1[1] = direction.y();
      contacts[i].fdir1[2] = direction.z();
      s.mu = params_.wheel_mu;
      s.mu2 = params_.wheel_mu;
    } else {
      s.mu = 0.5;  // chassis against walls, blocks and other robots
    }
    dJointID joint = dJointCreateContact(ode_world_.get(), contacts_.get(), &contacts[i]);
    dJointAttach(joint, ba, bb);  // a static geom has no body: attached to the world
  }
}

void Simulation::step(const double dt) {
  if (!healthy_ || !(dt > 0.0 && std::isfinite(dt))) return;
  vehicles_[0]->applyWheelSpeeds(drive_.update(time_, dt), params_.motor_torque);
  moveObstacles(dt);

  touching_.clear();
  dSpaceCollide(dynamic_space_.get(), this, &Simulation::nearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(dynamic_space_.get()),
                 reinterpret_cast<dGeomID>(ground_space_.get()), this, &Simulation::nearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(dynamic_space_.get()),
                 reinterpret_cast<dGeomID>(static_space_.get()), this, &Simulation::nearCallback);
  dWorldQuickStep(ode_world_.get(), dt);
  dJointGroupEmpty(contacts_.get());
  time_ += dt;

  for (const auto& [name, where] : touching_) {
    if (touched_.count(name) == 0) events_.push_back(CollisionEvent{time_, name, where});
  }
  touched_ = touching_;

  const std::array<double, 4> rates = vehicles_[0]->wheelRates();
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
  touched_.clear();
  events_.clear();
  vehicles_[0]->reset(world_.robot.start);
  vehicles_[0]->applyWheelSpeeds(WheelSpeeds{}, params_.motor_torque);
  moveObstacles(stepSize());
  dRandSetSeed(params_.seed);
}

Pose2 Simulation::robotPose() const { return vehicles_[0]->pose(); }
PlanarTwist Simulation::robotTwist() const { return vehicles_[0]->twist(); }
std::array<double, 4> Simulation::wheelAngles() const { return vehicles_[0]->wheelAngles(); }
std::array<double, 4> Simulation::wheelRates() const { return vehicles_[0]->wheelRates(); }
const std::array<const char*, 4>& Simulation::wheelJoints() const { return huskyWheelJoints(); }

Eigen::Isometry3d Simulation::laserInBase() const {
  const auto& laser = vehicles_[0]->model().laser;
  return laser ? *laser : Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.2));
}

std::vector<float> Simulation::scan() {
  const LaserParams& laser = params_.laser;
  const Eigen::Isometry3d pose = vehicles_[0]->basePose() * laserInBase();
  const Eigen::Vector3d origin = pose.translation();
  for (int i = 0; i < laser.rays; ++i) {
    const double angle = laser.angleMin() + i * laser.angleIncrement();
    const Eigen::Vector3d direction =
        pose.linear() * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
    dGeomRaySet(rays_[i], origin.x(), origin.y(), origin.z(), direction.x(), direction.y(),
                direction.z());
  }
  ranges_.assign(laser.rays, static_cast<float>(laser.range_max + 1.0));
  // Each ray against the geoms whose bounding boxes it crosses closer than its best hit so far,
  // with ODE's own ray tests (dCollide). The same answers as dSpaceCollide2 of the ray space with
  // the world's spaces, for half the time (0.11 ms a scan instead of 0.2-0.25 on the report
  // world): no space traversal, no callback per pair, and boxes beyond the best hit skipped.
  struct Target {
    dGeomID geom;
    dReal box[6];  // min x, max x, min y, max y, min z, max z
  };
  thread_local std::vector<Target> targets;
  targets.clear();
  for (dSpaceID space : {static_space_.get(), dynamic_space_.get()}) {
    for (int k = 0; k < dSpaceGetNumGeoms(space); ++k) {
      dGeomID geom = dSpaceGetGeom(space, k);
      const auto* t = static_cast<const GeomTag*>(dGeomGetData(geom));
      if (t == nullptr || t->owner == 0) continue;  // the robot does not see itself
      Target target{geom, {}};
      dGeomGetAABB(geom, target.box);
      targets.push_back(target);
    }
  }
  for (int i = 0; i < laser.rays; ++i) {
    dVector3 start, direction;
    dGeomRayGet(rays_[i], start, direction);
    float& best = ranges_[i];
    for (const Target& target : targets) {
      // Slab test of the ray against the box, up to the best hit so far.
      double enter = 0.0, leave = std::min<double>(best, laser.range_max);
      bool crosses = true;
      for (int axis = 0; axis < 3 && crosses; ++axis) {
        const double lo = target.box[2 * axis], hi = target.box[2 * axis + 1];
        if (std::abs(direction[axis]) < 1e-12) {
          crosses = start[axis] >= lo && start[axis] <= hi;
          continue;
        }
        double t1 = (lo - start[axis]) / direction[axis], t2 = (hi - start[axis]) / direction[axis];
        if (t1 > t2) std::swap(t1, t2);
        enter = std::max(enter, t1);
        leave = std::min(leave, t2);
        crosses = enter <= leave;
      }
      if (!crosses) continue;
      dContactGeom hit;
      if (dCollide(rays_[i], target.geom, 1, &hit, sizeof(dContactGeom)) > 0) {
        best = std::min(best, static_cast<float>(hit.depth));
      }
    }
  }
  for (float& r : ranges_) {
    if (r < laser.range_min) r = static_cast<float>(laser.range_max + 1.0);
  }
  return ranges_;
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
  const Box2& robot = world_.robot.footprint;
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

std::vector<CollisionEvent> Simulation::takeCollisionEvents() {
  std::vector<CollisionEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace rrt_replanner
