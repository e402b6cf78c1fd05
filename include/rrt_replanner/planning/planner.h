// The planner contract shared by every planner in the package (after OMPL's base::Planner): set
// up with a problem, a MotionChecker and a plain parameter struct; solve() until a termination
// condition, returning a status; a second solve() continues where the first stopped; clear()
// starts over. A planner never touches the map, only the checker.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rrt_replanner/collision/motion_checker.h"
#include "rrt_replanner/planning/tree.h"
#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner {

// Expected outcomes are statuses (broken parameters are exceptions, at construction).
enum class PlannerStatus {
  kSolved,            // a path to the goal region exists (maybe not the best one yet)
  kNoSolutionYet,     // the budget ended before the tree reached the goal region
  kStartInCollision,  // the footprint at the start touches an obstacle
  kGoalInCollision,   // no footprint at the goal, whatever its yaw, is free
  kOutOfBounds,       // start or goal outside the arena
  kGoalUnreachable,   // proven: not even a disk of half the footprint's width gets there
                      // (goalProvablyUnreachable; planners themselves cannot prove it)
  kInvalidInput,      // non-finite start or goal
};

const char* toString(PlannerStatus status);

// Start pose and goal position; the final yaw is free (doc/design.md, "Planning problem").
struct PlanningProblem {
  Pose2 start;
  Point2 goal;
  double start_time{0.0};  // s: when the robot is at the start (edges meet moving obstacles then)
};

// The report's values as defaults (doc/design.md, "Planning problem").
struct PlannerParams {
  double step_length{1.0};     // m: longest edge grown towards a sample
  double search_radius{5.0};   // m: neighbourhood of chooseParent and rewire (RRT*)
  double goal_bias{0.05};      // probability of sampling the goal
  double goal_tolerance{0.5};  // m: the goal region's radius
  bool informed{false};        // RRT*: sample the informed ellipse once solved (Gammell 2014)
  // RRT*: false, the report's fixed search_radius; true, Karaman & Frazzoli's shrinking radius
  // min(gamma (log n / n)^(1/d), search_radius) with d = 2 and
  // gamma = rewire_factor (2 (1 + 1/d))^(1/d) (area / unit disk)^(1/d), the bound of their IJRR
  // 2011 paper in the form OMPL's RRTstar uses, with the arena's area.
  bool shrinking_radius{false};
  // 1.1 is OMPL's default. Measured with informed_rrt_star at 5000 iterations, 20 seeds, on
  // report_static.yaml: 1.2 gives 0.4 % over the achievable optimum, 1.5 about the same cost at
  // 1.2 times the time, 2.0 0.0 % at 1.6 times the time.
  double rewire_factor{1.2};

  // Throws std::invalid_argument naming the first bad parameter.
  void validate() const;
};

// Why a problem cannot be planned at all, or kNoSolutionYet when it can: non-finite input, start
// or goal outside the arena, the start's footprint in collision at start_time, or no heading that
// fits at the goal among what never moves (a moving obstacle there now will have left).
PlannerStatus checkProblem(const MotionChecker& checker, const PlanningProblem& problem);

// Karaman & Frazzoli's neighbourhood radius for a tree of n nodes sampled over `measure` square
// metres (PlannerParams::shrinking_radius), capped at params.search_radius.
double shrinkingRadius(const PlannerParams& params, double measure, int n);

// When solve() stops: after `iterations` more iterations, or after `seconds`, whichever first,
// or when `after_iteration` says so.
struct Termination {
  long iterations{std::numeric_limits<long>::max()};
  double seconds{std::numeric_limits<double>::infinity()};
  // The observer hook: if set, called after every iteration; returning true ends solve() early.
  // It may read the planner's bestCost() (cheap for every planner) and the clock: the anytime
  // measure records each new best cost and when it came, and stops at a cost target, without
  // the planners knowing. Every planner gets it by running its budget through iterateWithin.
  std::function<bool()> after_iteration{};
};

// The budget loop of every planner: calls `iteration` until `termination` ends it (the clock is
// read before each iteration, and only when `seconds` is finite) or until an iteration or
// termination.after_iteration returns true (done early). Returns whether one did.
bool iterateWithin(const Termination& termination, const std::function<bool()>& iteration);

class Planner {
 public:
  virtual ~Planner() = default;

  virtual std::string name() const = 0;
  // Grows the tree until `termination`; continues the previous solve().
  virtual PlannerStatus solve(const Termination& termination) = 0;
  // Forgets the tree and the solution; the next solve() starts over (same problem, same RNG).
  virtual void clear() = 0;

  // The cheapest path to the goal region found so far (empty if none), start first.
  virtual std::vector<Pose2> bestPath() const = 0;
  // Its length in the plane (infinity if none).
  virtual double bestCost() const = 0;
  virtual const Tree& tree() const = 0;
  // Iterations (samples) done since the last clear().
  virtual long iterations() const = 0;
};

// Builds a planner by name; throws std::invalid_argument for an unknown name. `rng` is owned by
// the caller and must outlive the planner.
// - "rrt": the report's RRT.
// - "rrt_star": the report's RRT* (uniform samples, fixed search_radius).
// - "informed_rrt_star": RRT* with informed sampling once solved and Karaman & Frazzoli's
//   shrinking radius over the sampled region (capped at search_radius).
// - "bit_star": Batch Informed Trees (bit_star.h); iterations count samples drawn.
// - "rrt_connect": Kuffner & LaValle's RRT-Connect, a start tree and a goal tree (rrt_connect.h).
// - "birrt_star": a bidirectional RRT*, both trees rewired, anytime (birrt_star.h).
std::unique_ptr<Planner> makePlanner(const std::string& algorithm,
                                     std::shared_ptr<const MotionChecker> checker,
                                     const PlanningProblem& problem, const PlannerParams& params,
                                     std::mt19937_64& rng);

// The names makePlanner knows, for --help and errors.
std::vector<std::string> staticPlannerNames();

}  // namespace rrt_replanner
