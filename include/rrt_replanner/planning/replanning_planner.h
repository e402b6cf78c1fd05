// The contract of a replanning algorithm: asked again and again for a path from wherever the robot
// is to the same goal, against the latest predictions of the moving obstacles, it may keep what it
// learnt between calls. Modified RRT* (the report's Algorithms 3-4) keeps nothing and plans from
// scratch; Dynamic RRT (Algorithms 5-8) repairs a tree rooted at the goal. Repair-based planners
// such as RRTX (Otte & Frazzoli 2016) or RT-RRT* fit the same contract.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/planner.h"

namespace rrt_replanner {

class ReplanningPlanner {
 public:
  virtual ~ReplanningPlanner() = default;

  virtual std::string name() const = 0;
  // Forgets everything learnt (a new goal, a new map).
  virtual void reset() = 0;
  // A path from problem.start at problem.start_time to the goal region, free for `checker` (the
  // static world and the current predictions), found within `budget`. kSolved: path() has it.
  virtual PlannerStatus replan(const PlanningProblem& problem,
                               std::shared_ptr<const MotionChecker> checker,
                               const Termination& budget) = 0;
  // The last path found, start first, each yaw the heading of the edge that reaches it; empty
  // after a failed replan.
  virtual const std::vector<Pose2>& path() const = 0;
  // The search tree, to show (null before the first replan).
  virtual const Tree* tree() const = 0;
  // Samples the last replan drew: 0 when it answered from what it kept (Dynamic RRT reconnecting
  // to its repaired tree), the whole budget for a planner that starts from scratch.
  virtual long lastSamples() const = 0;
  // On a control cycle without a replan (the robot's path is still free): a planner that keeps
  // a graph may go on improving it within `budget` (a share of it, so the cycle stays short) and
  // return true when path() is then a path from problem.start shorter than `to_beat` (m), checked
  // as replan()'s paths are, that the robot should drive instead. The default does nothing.
  virtual bool improve(const PlanningProblem& /*problem*/,
                       std::shared_ptr<const MotionChecker> /*checker*/,
                       const Termination& /*budget*/, double /*to_beat*/) {
    return false;
  }
};

// Builds a replanning algorithm by name (replanningPlannerNames); throws std::invalid_argument for
// others. `horizon`: seconds ahead that predictions are trusted. `rng` is the caller's and must
// outlive the planner.
std::unique_ptr<ReplanningPlanner> makeReplanningPlanner(const std::string& algorithm,
                                                         const PlannerParams& params,
                                                         double horizon, std::mt19937_64& rng);

// "rrt" (RRT planned again from scratch), "rrt_star" and "modified_rrt_star" (the same: the
// report's Modified RRT*), "modified_informed_rrt_star" (informed RRT* for each plan), "drrt"
// (Dynamic RRT), "rrtx" (RRTX), "modified_bit_star" (BIT* for each plan).
std::vector<std::string> replanningPlannerNames();

}  // namespace rrt_replanner
