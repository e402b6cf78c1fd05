// sim_node's loop as decisions, without ROS: one turn per physics step, and before each step what
// is due in ROS time (each stream at its own period), whether the step is a lockstep period (the
// state goes out, the period is announced and the step waits for the command that answers it),
// whether the run is paused, and how long to wait after the step to hold the real-time factor.
// The node does what it is told: it publishes, waits, sleeps and steps.
//
// ROS time is sim time plus kStart (ROS reads a zero time as "no time yet", so the first period,
// at sim time 0, is stamped like every other) plus the sim time of every reset: it never runs
// backwards. Pacing holds ROS time at real_time_factor times the wall time since the run began or
// its last pause ended. Wall time spent waiting for a lockstep controller counts as run time: the
// steps after a long wait go unpaced until ROS time has caught up.
#pragma once

#include <optional>

#include "rrt_replanner/sim/simulation.h"

namespace rrt_replanner {

// The physics steps and the laser's scans keep the simulation's rates (SimParams); the ground-truth
// clearance goes out at the period an episode samples it (ClearanceStatsParams).
struct SimLoopParams {
  double real_time_factor{1.0};   // sim seconds per wall second; 0: as fast as possible
  double state_rate{50.0};        // Hz of ROS time: odometry, tf, ground truth
  double joint_state_rate{10.0};  // Hz: the wheels
  double obstacle_rate{10.0};     // Hz: the moving obstacles' ground truth and markers
  bool lockstep{false};           // step only once the controller answered each period
  double lockstep_period{0.05};   // s of sim time
  bool paused{false};             // at the start
  // Throws std::invalid_argument naming the parameter (the node's name for it).
  void validate() const;
};

// What goes out before one physics step.
struct Due {
  bool clock{false};
  bool state{false};  // at every lockstep period too: its command answers the pose of now
  bool joints{false};
  bool scan{false};
  bool obstacles{false};
  bool clearance{false};
  bool callbacks{false};  // a round of the node's callbacks (commands, services)
  // A lockstep period: announce it once everything above is out, and step only after its command.
  bool lockstep{false};
  // The first lockstep period: once the clock is out, wait for the controller to say it is ready.
  bool await_controller{false};
};

class SimClock {
 public:
  static constexpr double kStart = 1.0;             // s: ROS time at sim time 0
  static constexpr double kIdle = 0.01;             // s of wall time per turn while paused
  static constexpr double kClockPeriod = 0.01;      // s of ROS time between /clock messages
  static constexpr double kCallbackPeriod = 0.005;  // s of ROS time between callback rounds

  // Throws std::invalid_argument for bad parameters (SimLoopParams::validate).
  SimClock(const SimLoopParams& params, const SimParams& sim);

  double rosTime(double sim_time) const { return offset_ + sim_time; }
  double offset() const { return offset_; }  // ROS time of the simulation's t = 0
  // The simulation goes back to t = 0 from `sim_time`; ROS time goes on from where it was.
  void reset(double sim_time) { offset_ += sim_time; }

  void setPaused(bool paused) { paused_ = paused; }
  bool paused() const { return paused_; }
  // While paused: the next turns step one laser period of physics, then the run is paused again.
  void requestStep();
  long requestedSteps() const { return requested_steps_; }

  // The turn at `sim_time`, at `wall_now` (s since any fixed origin): nothing while paused with no
  // step requested (the node publishes the clock, idles for kIdle and takes its callbacks), else
  // what is due before this turn's step.
  std::optional<Due> turn(double sim_time, double wall_now);
  // Wall seconds to wait after the step that reached `sim_time`, at `wall_now`.
  double delayAfterStep(double sim_time, double wall_now) const;

 private:
  // One stream's times in ROS time: due from kStart on, then every period; after a gap, at once
  // and from then on a period later (no burst to catch up).
  struct Schedule {
    double period;
    double next{kStart};
    bool due(double now);
  };

  SimLoopParams params_;
  long steps_per_scan_;
  double offset_{kStart};
  bool paused_;
  long requested_steps_{0};
  Schedule clock_, state_, joints_, scan_, obstacles_, clearance_, callbacks_, lockstep_;
  bool announced_lockstep_{false};  // the first lockstep period is behind
  bool anchored_{false};  // pacing has an origin: the first turn that stepped after idling
  double anchor_ros_{0.0}, anchor_wall_{0.0};
};

}  // namespace rrt_replanner
