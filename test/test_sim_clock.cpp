// sim_node's loop without ROS (SimClock): what is due before each physics step, ROS time across
// resets, pause and single steps, lockstep periods, and pacing against the wall clock.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "rrt_replanner/sim/sim_clock.h"

using namespace rrt_replanner;

namespace {

constexpr double kStep = 0.001;  // s: SimParams' default physics rate, 1000 Hz

// Runs `steps` turns from `sim_time` (advanced by kStep after each that steps) at a fixed wall
// time, and counts what was due.
std::map<std::string, int> countDue(SimClock& clock, double& sim_time, const int steps) {
  std::map<std::string, int> count;
  for (int i = 0; i < steps; ++i) {
    const std::optional<Due> due = clock.turn(sim_time, 0.0);
    if (!due) continue;
    count["clock"] += due->clock;
    count["state"] += due->state;
    count["joints"] += due->joints;
    count["scan"] += due->scan;
    count["obstacles"] += due->obstacles;
    count["clearance"] += due->clearance;
    count["callbacks"] += due->callbacks;
    count["lockstep"] += due->lockstep;
    count["await_controller"] += due->await_controller;
    sim_time += kStep;
  }
  return count;
}

}  // namespace

TEST(SimClock, EachStreamAtItsRateFromTheFirstStep) {
  SimClock clock(SimLoopParams{}, SimParams{});
  double sim_time = 0.0;
  const std::optional<Due> first = clock.turn(sim_time, 0.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_TRUE(first->clock && first->state && first->joints && first->scan && first->obstacles &&
              first->clearance && first->callbacks)
      << "everything goes out at the start";
  sim_time += kStep;
  std::map<std::string, int> count = countDue(clock, sim_time, 999);  // the rest of 1 s
  EXPECT_EQ(count["clock"] + 1, 100);
  EXPECT_EQ(count["state"] + 1, 50);
  EXPECT_EQ(count["joints"] + 1, 10);
  EXPECT_EQ(count["scan"] + 1, 20);
  EXPECT_EQ(count["obstacles"] + 1, 10);
  EXPECT_EQ(count["clearance"] + 1, 20) << "at ClearanceStatsParams' period";
  EXPECT_EQ(count["callbacks"] + 1, 200);
  EXPECT_EQ(count["lockstep"], 0) << "no lockstep unless asked";
}

TEST(SimClock, RosTimeStartsAfterZeroAndGoesOnAcrossResets) {
  SimClock clock(SimLoopParams{}, SimParams{});
  EXPECT_EQ(clock.rosTime(0.0), SimClock::kStart) << "a zero stamp means 'no time' to ROS";
  double sim_time = 0.0;
  countDue(clock, sim_time, 2500);
  clock.reset(sim_time);  // the simulation goes back to 0 after 2.5 s
  EXPECT_NEAR(clock.rosTime(0.0), SimClock::kStart + 2.5, 1e-9);
  EXPECT_NEAR(clock.offset(), SimClock::kStart + 2.5, 1e-9);
  sim_time = 0.0;
  const std::map<std::string, int> count = countDue(clock, sim_time, 1000);
  EXPECT_EQ(count.at("scan"), 20) << "the schedule goes on: no burst, no gap";
}

TEST(SimClock, PausedUntilAStepIsRequestedThenOneLaserPeriod) {
  SimLoopParams params;
  params.paused = true;
  SimClock clock(params, SimParams{});
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(clock.turn(0.0, i * SimClock::kIdle).has_value());
  clock.requestStep();
  EXPECT_EQ(clock.requestedSteps(), 50) << "1000 Hz physics, 20 Hz laser";
  double sim_time = 0.0;
  int stepped = 0;
  for (int i = 0; i < 80; ++i) {
    if (clock.turn(sim_time, 1.0).has_value()) {
      ++stepped;
      sim_time += kStep;
    }
  }
  EXPECT_EQ(stepped, 50);
  EXPECT_TRUE(clock.paused());
  clock.setPaused(false);
  EXPECT_TRUE(clock.turn(sim_time, 1.0).has_value());
}

TEST(SimClock, LockstepPeriodsAwaitTheControllerOnceAndSendTheState) {
  SimLoopParams params;
  params.lockstep = true;
  params.lockstep_period = 0.05;
  params.state_rate = 1.0;  // slower than the periods: each period sends the state all the same
  SimClock clock(params, SimParams{});
  double sim_time = 0.0;
  const std::optional<Due> first = clock.turn(sim_time, 0.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_TRUE(first->lockstep && first->await_controller && first->state);
  sim_time += kStep;
  const std::map<std::string, int> count = countDue(clock, sim_time, 999);
  EXPECT_EQ(count.at("lockstep") + 1, 20);
  EXPECT_EQ(count.at("await_controller"), 0) << "only before the first period";
  EXPECT_EQ(count.at("state"), count.at("lockstep"));
}

TEST(SimClock, PacesRosTimeAtTheRealTimeFactor) {
  for (const double factor : {1.0, 4.0}) {
    SimLoopParams params;
    params.real_time_factor = factor;
    SimClock clock(params, SimParams{});
    ASSERT_TRUE(clock.turn(0.0, 100.0).has_value());
    // The first step is not held back by the clock's start at kStart.
    EXPECT_NEAR(clock.delayAfterStep(kStep, 100.0), kStep / factor, 1e-12);
    // Behind the wall clock: no wait (and no slow-down to make up for it).
    EXPECT_EQ(clock.delayAfterStep(kStep, 100.5), 0.0);
    // 2 s of sim time later, 0.25 s of wall time went by.
    EXPECT_NEAR(clock.delayAfterStep(2.0, 100.25), 2.0 / factor - 0.25, 1e-9);
  }
  SimLoopParams fastest;
  fastest.real_time_factor = 0.0;
  SimClock clock(fastest, SimParams{});
  ASSERT_TRUE(clock.turn(0.0, 100.0).has_value());
  EXPECT_EQ(clock.delayAfterStep(5.0, 100.0), 0.0) << "0: as fast as possible";
}

TEST(SimClock, APauseIsNotMadeUpFor) {
  SimClock clock(SimLoopParams{}, SimParams{});  // real time
  ASSERT_TRUE(clock.turn(0.0, 10.0).has_value());
  clock.setPaused(true);
  EXPECT_FALSE(clock.turn(kStep, 10.001).has_value());
  clock.setPaused(false);
  ASSERT_TRUE(clock.turn(kStep, 70.0).has_value());  // a minute later
  EXPECT_NEAR(clock.delayAfterStep(2 * kStep, 70.0), kStep, 1e-12)
      << "paced from where the pause ended, not run flat out to catch up";
}

TEST(SimClock, BadParametersAreRefusedByName) {
  const auto message = [](const SimLoopParams& params) -> std::string {
    try {
      SimClock clock(params, SimParams{});
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "accepted";
  };
  SimLoopParams p;
  p.real_time_factor = -1.0;
  EXPECT_EQ(message(p), "real_time_factor must be >= 0");
  p = SimLoopParams{};
  p.state_rate = 0.0;
  EXPECT_EQ(message(p), "state_rate must be > 0");
  p = SimLoopParams{};
  p.joint_state_rate = std::nan("");
  EXPECT_EQ(message(p), "joint_state_rate must be > 0");
  p = SimLoopParams{};
  p.obstacle_rate = -5.0;
  EXPECT_EQ(message(p), "obstacle_rate must be > 0");
  p = SimLoopParams{};
  p.lockstep_period = 0.0;
  EXPECT_EQ(message(p), "accepted") << "the period matters only in lockstep";
  p.lockstep = true;
  EXPECT_EQ(message(p), "lockstep_period must be > 0");
  SimParams sim;
  sim.laser.rate = 0.0;
  EXPECT_THROW(SimClock(SimLoopParams{}, sim), std::invalid_argument);
}
