// experiment: the package's cores without a ROS master, for reproducible checks, tables and
// benchmarks. Contract: doc/design.md, "The experiment command line".
#include <iostream>
#include <string>
#include <vector>

#include "arguments.h"
#include "commands.h"

namespace {

const char* const kUsage = R"(usage: experiment <verb> --world FILE [options]
       experiment replay BAG [options]

Runs rrt_replanner's cores in one process, without a ROS master. Prints one JSON object per
result on stdout; logs go to stderr; bad input exits 2 with a one-line reason.

verbs:
  check   swept check of one edge (rotate in place, drive straight) or of a batch of cases
            --world FILE             world file (format 1, see worlds/)
            --from x,y,yaw --to x,y,yaw
            [--t0 S] [--t1 S]        time interval of the edge (default: t0 = 0, t1 from the
                                     timing speeds 0.5 m/s and 1.0 rad/s)
            [--cases FILE]           JSON {"cases": [{"from": [x,y,yaw], "to": [x,y,yaw],
                                     "t0": s, "t1": s}, ...]} instead of --from/--to; prints one
                                     line per case, then {"cases", "colliding",
                                     "checks_per_second"}
            [--footprint L,W]        robot rectangle instead of the URDF's footprint
            [--margin M]             safety margin per side (default 0.1 m)
            [--narrowphase sat|fcl]  separating axes (default) or FCL GJK on the swept hull
            -> {"collides": bool, "time_of_contact": s|null, "obstacle": name|null}

  plan    one planner run on the world's walls and blocks (moving obstacles ignored)
            --world FILE --algorithm rrt|rrt_star|informed_rrt_star|bit_star
                                     |rrt_connect|birrt_star
            [--iterations N]         default 5000
            [--seed S]               default 0 (std::mt19937_64)
            [--start x,y,yaw] [--goal x,y,yaw]   default: the world's
            [--picture FILE.png|svg] world, tree, path and optimum reference, with a legend
            [--step-length M] [--search-radius M] [--goal-bias P] [--goal-tolerance M]
            [--margin M]
            -> {"solved", "status", "cost", "path": [[x,y,yaw], ...], "iterations", "nodes",
                "time_ms", "algorithm", "seed"}

  table1  the report's Table 1: each algorithm at each iteration budget over K seeds
            --world FILE [--seeds K] (default 20) [--iterations 1000,2500,5000]
            [--algorithms rrt,rrt_star] [--with-ompl] (OMPL's RRT / RRTstar, same run)
            [--jobs N]               the seeds in N worker processes (costs as with 1; the
                                     times are measured side by side: N at most the free cores)
            and the options of plan that set the problem
            -> one line per (algorithm, iterations): solved, cost mean/sd/min/max, time
               mean/median, optimum_lower_bound, optimum_achievable, cost_over_achievable,
               with --with-ompl also ompl_* figures, time_ratio_vs_ompl, cost_ratio_vs_ompl
            [--measure budget,anytime] (default budget) anytime: every algorithm and, with
            --with-ompl, each of --ompl-planners (default all: RRT, RRTstar, InformedRRTstar,
            BITstar, ABITstar, AITstar, RRTConnect, RRTsharp) per seed within --time-limit S
            (default 1), stopped at 1.02x the achievable optimum
            -> one line per planner ("measure": "anytime"): time_to_first_ms and
               time_to_1.10x_ms / 1.05x / 1.02x, each {reached, min, p25, median, p75, max}
               over all seeds (an unreached level counts as later than any time), and one
               ("measure": "anytime_curve") of the median best cost at log-spaced times;
               [--plot FILE.png|svg] draws the curves
            [--records] also one line per (algorithm, seed) run ("record": "budget"/"anytime")

  sim-bench  the ODE simulation in-process, laser on, the robot driving a fixed slalom
            --world FILE [--seconds S] (default 60) [--physics-hz H] (default 1000)
            [--laser-hz R] (default 20) [--seed N]
            -> {"sim_seconds", "wall_seconds", "real_time_factor", "physics_hz", "scans",
                "collisions", "healthy"}

  episode  the simulator and the replanner in one process at sim time (no master): perception
           from the laser, replanning (Modified RRT*, Dynamic RRT or RRTX), path following
            --world FILE [--algorithm drrt|modified_rrt_star|modified_informed_rrt_star|
                                      rrtx|rrt|rrt_star|modified_bit_star]
                                      (default modified_rrt_star)
            [--iterations N] (per plan, default 1000) [--seed S] [--max-sim-time S] (300)
            [--margin M] [--horizon S] (8 s of path checked against predictions)
            [--latency measured|zero] (planning time passes in the sim, or not: zero is
                                     reproducible bit for bit)
            [--max-linear V] (1.0 m/s cruise) [--accel-noise A] (1 m/s^2, the tracker's)
            [--manoeuvre-time S] (0.5) [--reversal-time S] (3: predictions reaching back)
            [--slow-distance M] (2.5: a tracked obstacle this close slows the robot)
            [--no-shortcut] [--no-back-off] [--pursuit-only] (turn a safety piece off)
            -> {"reached_goal", "collisions", "sim_time_s", "wall_time_s", "path_length",
                "replans", "first_plan_ms", "replan_ms": {"median", "p99", "max"},
                "replans_by_outcome": {"reused"|"searched"|"failed": {"replans", "ms_median"}},
                "improve_ms": {"median", "p99", "max"}, "improvements", ...} (reused: a path
               without drawing a sample; improve: the planner's work on the cycles between
               replans, rrtx's growth and shorter paths); in a world of several
               robots, one line per robot, each with its "robot" and "namespace" first

  table2   the report's Table 2: episodes at each iteration budget per plan, over K seeds
            --world FILE [--seeds K] (20) [--iterations 1000,2500,5000]
            [--algorithms drrt,modified_rrt_star] (the default; also rrtx, ...) and episode's
            options
            [--jobs N] [--shard K/N] [--records]   as sweep's (table2 is a sweep of one world)
            -> one line per (algorithm, iterations): reached, collisions, time to goal and
               path length mean/sd/median (reached goals), replan latency median/p99/max and
               by outcome (as episode's), improve_ms_median/p99

  sweep    a grid of episodes: worlds x algorithms x values of episode options x seeds
            --worlds A.yaml,B.yaml [--algorithms drrt,modified_rrt_star] [--seeds K] (20)
            [--set OPTION=V1,V2,...] (repeatable: iterations or an episode option, e.g.
                                     --set iterations=1000,2500 --set horizon=4,8; default
                                     iterations 1000) and episode's other options
            [--jobs N]               N worker processes (default 1); the rows are the same
                                     for every N: at --latency zero bit for bit but for the
                                     wall-clock timings (the *ms* fields), which no two runs
                                     share; at measured latency the timings steer the
                                     episodes, so they differ as two runs of --jobs 1 do
            [--shard K/N]            only the units (cell, seed) with index % N == K, K from 0
                                     (as SLURM_ARRAY_TASK_ID); prints records
            [--records]              one record per episode and robot instead of the rows:
                                     episode's line with "sweep" (the grid's fingerprint),
                                     "unit", "units", "cell", "robot_index", "robots", "row"
                                     and "samples" (the row's inputs at full precision)
            -> one line per (world, algorithm, values): table2's fields, each --set option
               named as its value's key (launch_free_scripts/slurm_sweep.sh: a Slurm array)

  merge    the rows of table2 or sweep from the records of their shards
            [FILE ...]               record lines (default: stdin), in any order
            -> the rows the unsharded run prints; exits 2 on records of different grids, a
               unit twice or units missing

  replay   planner_node run again on a bag of it (demo.sh --bag, record.sh), no master: its
           inputs in the order the simulator published them, each control cycle's command set
           beside the lockstep/cmd_vel recorded for that period
            BAG                      the recording
            [--world FILE] [--algorithm A] [--iterations N] [--seed S] [--control-rate HZ]
            [--world-goal]           instead of the bag's /planner/config (planner_node's
                                     settings; without one, planner_node's defaults, --world
                                     required)
            [--namespace NS]         the planner's namespace in the bag (/husky_a/odom,
                                     /husky_a/planner/config...; default the root)
            [--robot NAME]           the world's robot it drove (default the config's; a
                                     config without one: the robot in NS, else the first)
            [--compare]              exit 1 unless every recorded command was reproduced
                                     (within 1e-9, relative), at least one was compared, and
                                     every recorded move_base/result reproduced
            -> per cycle {"type": "cycle", "stamp", "t", "linear", "angular", "has_pose",
               "state", "recorded_linear", "recorded_angular", "diff_linear", "diff_angular"};
               {"type": "plan"|"replan", ..., "outcome", "reason"}; {"type": "goal", "source",
               "id", ..., "taken", "error"}; {"type": "goal_end", "id", "status", "text"}; last
               {"type": "summary", "robot", "cycles", "cycles_compared", "mismatches",
                "missing_cycles", "goal_ends_not_reproduced", "max_abs_diff_linear",
                "max_abs_diff_angular", "replans", ...}

  map      the world's static part (arena, walls, blocks) as a map_server map: a cell is
           occupied where its centre is in a wall or block; a world file's `map:` takes it back
            --world FILE --out DIR/NAME.yaml (and DIR/NAME.pgm beside it)
            [--resolution M]         cell side (default 0.05 m)
            -> {"map", "width", "height", "resolution", "origin", "rectangles"}

  --help  this text
)";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    std::cout << kUsage;
    return all.empty() ? 2 : 0;
  }
  const std::string verb = all[0];
  const std::vector<std::string> args(all.begin() + 1, all.end());
  for (const std::string& arg : args) {
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
  }
  try {
    if (verb == "check") return rrt_replanner::experiment::runCheck(args);
    if (verb == "plan") return rrt_replanner::experiment::runPlan(args);
    if (verb == "table1") return rrt_replanner::experiment::runTable1(args);
    if (verb == "sim-bench") return rrt_replanner::experiment::runSimBench(args);
    if (verb == "episode") return rrt_replanner::experiment::runEpisode(args);
    if (verb == "table2") return rrt_replanner::experiment::runTable2(args);
    if (verb == "replay") return rrt_replanner::experiment::runReplay(args);
    if (verb == "map") return rrt_replanner::experiment::runMap(args);
    if (verb == "sweep") return rrt_replanner::experiment::runSweep(args);
    if (verb == "merge") return rrt_replanner::experiment::runMerge(args);
    std::cerr << "experiment: unknown verb '" << verb << "' (see experiment --help)" << std::endl;
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "experiment: " << error.what() << std::endl;
    return 2;
  }
}
