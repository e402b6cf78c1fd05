#include "rrt_replanner/sim/sim_clock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rrt_replanner/sim/clearance_stats.h"

namespace rrt_replanner {

void SimLoopParams::validate() const {
  // Infinite rates and factors are fine: due at every step, never waiting.
  if (!(real_time_factor >= 0.0)) throw std::invalid_argument("real_time_factor must be >= 0");
  const auto positive = [](const double value, const char* name) {
    if (!(value > 0.0)) throw std::invalid_argument(std::string(name) + " must be > 0");
  };
  positive(state_rate, "state_rate");
  positive(joint_state_rate, "joint_state_rate");
  positive(obstacle_rate, "obstacle_rate");
  if (lockstep) positive(lockstep_period, "lockstep_period");
}

bool SimClock::Schedule::due(const double now) {
  if (now + 1e-9 < next) return false;
  next = std::max(next + period, now);
  return true;
}

SimClock::SimClock(const SimLoopParams& params, const SimParams& sim)
    : params_((params.validate(), sim.validate(), params)),
      steps_per_scan_(std::max(1L, std::lround(sim.physics_rate / sim.laser.rate))),
      paused_(params.paused),
      clock_{kClockPeriod},
      state_{1.0 / params.state_rate},
      joints_{1.0 / params.joint_state_rate},
      scan_{1.0 / sim.laser.rate},
      obstacles_{1.0 / params.obstacle_rate},
      clearance_{ClearanceStatsParams{}.period},
      callbacks_{kCallbackPeriod},
      lockstep_{params.lockstep_period} {}

void SimClock::requestStep() { requested_steps_ += steps_per_scan_; }

std::optional<Due> SimClock::turn(const double sim_time, const double wall_now) {
  if (paused_ && requested_steps_ == 0) {
    anchored_ = false;  // pace from where the pause ends
    return std::nullopt;
  }
  if (requested_steps_ > 0) --requested_steps_;
  const double now = rosTime(sim_time);
  if (!anchored_) {
    anchored_ = true;
    anchor_ros_ = now;
    anchor_wall_ = wall_now;
  }
  Due due;
  due.clock = clock_.due(now);
  due.lockstep = params_.lockstep && lockstep_.due(now);
  due.await_controller = due.lockstep && !announced_lockstep_;
  announced_lockstep_ = announced_lockstep_ || due.lockstep;
  due.state = state_.due(now) || due.lockstep;
  due.joints = joints_.due(now);
  due.scan = scan_.due(now);
  due.obstacles = obstacles_.due(now);
  due.clearance = clearance_.due(now);
  due.callbacks = callbacks_.due(now);
  return due;
}

double SimClock::delayAfterStep(const double sim_time, const double wall_now) const {
  if (!(params_.real_time_factor > 0.0) || !anchored_) return 0.0;
  const double target = (rosTime(sim_time) - anchor_ros_) / params_.real_time_factor;
  return std::max(0.0, target - (wall_now - anchor_wall_));
}

}  // namespace rrt_replanner
