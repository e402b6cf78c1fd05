// How a moving obstacle follows its path's exact pose(t) (the world file's `drive`):
// - kinematic: placed at pose(t) every step and given its velocity: it pushes whatever it meets
//   and nothing pushes it back;
// - wheels: its own motors track pose(t) through a skid-steer drive with the robot's limits, as
//   the report's Huskies did: it turns on the spot at a corner, then catches up, and what it runs
//   into can stop it.
#pragma once

#include <memory>

#include "rrt_replanner/sim/skid_steer.h"
#include "rrt_replanner/sim/vehicle.h"
#include "rrt_replanner/world/trajectory.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

class ObstacleDriver {
 public:
  virtual ~ObstacleDriver() = default;
  // Drives the obstacle over the step from sim time `time` to `time + dt`.
  virtual void drive(double time, double dt) = 0;
  // Puts the obstacle back at pose(0), at rest, as at the start.
  virtual void reset() = 0;
};

class KinematicDriver final : public ObstacleDriver {
 public:
  // `vehicle` must be kinematic; both must outlive the driver.
  KinematicDriver(Vehicle& vehicle, const Trajectory& trajectory);
  void drive(double time, double dt) override;
  void reset() override;

 private:
  Vehicle& vehicle_;
  const Trajectory& trajectory_;
};

// The wheel driver's tracking controller: the path's speed plus corrections proportional to the
// errors in the obstacle's frame. With these a 0.5 m/s patrol stays within 0.3 m of pose(t)
// through its reversals (test_simulation).
struct TrackingGains {
  double along{1.5};    // m/s of speed per m that the obstacle lags behind pose(t)
  double heading{3.0};  // rad/s of turn per rad of heading error
  double cross{2.0};    // rad/s of turn per m that pose(t) lies to the side
};

class WheelDriver final : public ObstacleDriver {
 public:
  // `vehicle` (driven, not kinematic) and `trajectory` must outlive the driver.
  WheelDriver(Vehicle& vehicle, const Trajectory& trajectory, const DriveLimits& limits,
              double motor_torque, const TrackingGains& gains = {});
  void drive(double time, double dt) override;
  void reset() override;

 private:
  Vehicle& vehicle_;
  const Trajectory& trajectory_;
  SkidSteerDrive drive_;
  double motor_torque_;
  TrackingGains gains_;
};

// The driver that `obstacle.drive` names for `vehicle`, built as that mode asks.
std::unique_ptr<ObstacleDriver> makeObstacleDriver(const MovingObstacle& obstacle, Vehicle& vehicle,
                                                   const DriveLimits& limits, double motor_torque);

}  // namespace rrt_replanner
