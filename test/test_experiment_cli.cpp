// The `experiment` executable's contract: JSON on stdout, one-line errors and exit status 2 on bad
// input (doc/design.md, "The experiment command line").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "experiment_invocation.h"

TEST(ExperimentCli, HelpListsTheVerbs) {
  const Invocation run = experiment("--help");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("check"), std::string::npos);
}

TEST(ExperimentCli, SingleCheckPrintsOneJsonLine) {
  const Invocation run =
      experiment("check --world " + kWorlds + "report.yaml --from -12,12,0 --to 12,12,0");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.substr(0, 40), "{\"collides\": true, \"time_of_contact\": 8.");
  EXPECT_NE(run.out.find("\"obstacle\": \"block_1\""), std::string::npos) << run.out;
  EXPECT_EQ(lines(run.out), 1);
}

TEST(ExperimentCli, FreeEdgeHasNulls) {
  const Invocation run = experiment("check --world " + kWorlds +
                                    "report_static.yaml --from -12,12,0 --to -11,12,0 --margin 0");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "{\"collides\": false, \"time_of_contact\": null, \"obstacle\": null}\n");
}

TEST(ExperimentCli, FootprintOverride) {
  // A 0.2 m robot fits where the Husky does not: 0.3 m beside block_7's face.
  const std::string edge = " --from -4.7,6,1.5708 --to -4.7,8,1.5708 --margin 0";
  EXPECT_NE(experiment("check --world " + kWorlds + "report_static.yaml" + edge).out.find("true"),
            std::string::npos);
  EXPECT_NE(
      experiment("check --world " + kWorlds + "report_static.yaml" + edge + " --footprint 0.2,0.2")
          .out.find("false"),
      std::string::npos);
}

TEST(ExperimentCli, BatchOfCases) {
  const std::string cases = ::testing::TempDir() + "cases.json";
  std::ofstream(cases) << R"({"cases": [
    {"from": [-12, 12, 0], "to": [-11, 12, 0]},
    {"from": [-12, 12, 0], "to": [12, 12, 0], "t0": 1.0},
    {"from": [0, 3, 0], "to": [0, 3, 0], "t0": 0, "t1": 10}
  ]})";
  const Invocation run = experiment("check --world " + kWorlds + "report.yaml --cases " + cases);
  EXPECT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(lines(run.out), 4) << run.out;
  EXPECT_NE(run.out.find("\"cases\": 3, \"colliding\": 2, \"checks_per_second\": "),
            std::string::npos)
      << run.out;
  // The third case waits on husky_obs_1's path: it drives into the robot.
  EXPECT_NE(run.out.find("husky_obs_1"), std::string::npos) << run.out;
}

TEST(ExperimentCli, BadInputIsOneLineAndExitTwo) {
  const std::string world = " --world " + kWorlds + "report.yaml";
  for (const std::string& args :
       {std::string("check --world /nonexistent.yaml --from 0,0,0 --to 1,0,0"),
        "check" + world + " --from 0,0 --to 1,0,0", "check" + world + " --from 0,0,0 --to 1,0,nan",
        "check" + world + " --from 0,0,0", "check" + world + " --from 0,0,0 --to 1,0,0 --bogus 1",
        "check" + world + " --from 0,0,0 --to 1,0,0 --t0 5 --t1 4",
        "check" + world + " --from 0,0,0 --to 1,0,0 --margin -1",
        "check" + world + " --cases /nope.json", std::string("frobnicate") + world}) {
    expectUsageError(args);
  }
}

TEST(ExperimentCli, WorldFileErrorNamesFileLineField) {
  const std::string bad = ::testing::TempDir() + "bad_world.yaml";
  std::ofstream(bad) << "format: 1\nname: x\narena: {size: [10, 10], wall_thickness: 0.5, "
                        "wall_height: oops}\n";
  const Invocation run = experiment("check --world " + bad + " --from 0,0,0 --to 1,0,0");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find(bad + ":3: arena.wall_height: expected a number"), std::string::npos)
      << run.err;
}

TEST(ExperimentCli, PlanPrintsThePathAndDrawsPictures) {
  const std::string png = ::testing::TempDir() + "plan.png";
  const std::string svg = ::testing::TempDir() + "plan.svg";
  std::remove(png.c_str());
  std::remove(svg.c_str());
  const std::string plan = "plan --world " + kWorlds +
                           "report_static.yaml --algorithm rrt_star --iterations 1500 --seed 4";
  const Invocation run = experiment(plan + " --picture " + png);
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(lines(run.out), 1);
  EXPECT_EQ(run.out.rfind("{\"solved\": true, \"status\": \"solved\", \"cost\": ", 0), 0u)
      << run.out;
  EXPECT_NE(run.out.find("\"path\": [[-12, 12, 0], "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"iterations\": 1500"), std::string::npos);
  std::ifstream picture(png, std::ios::binary);
  char magic[4] = {};
  picture.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  // Same seed, same answer; an SVG too.
  const Invocation again = experiment(plan + " --picture " + svg);
  EXPECT_EQ(again.out.substr(0, again.out.find("\"time_ms\"")),
            run.out.substr(0, run.out.find("\"time_ms\"")));
  std::ifstream vector_picture(svg);
  std::string head;
  std::getline(vector_picture, head);
  EXPECT_NE(head.find("<?xml"), std::string::npos);
}

TEST(ExperimentCli, PlanStatusesAndBadParameters) {
  const std::string world = " --world " + kWorlds + "report_static.yaml";
  // A start inside block_1: the JSON says so, and so do stderr and the exit status.
  const Invocation blocked =
      experiment("plan" + world + " --algorithm rrt --iterations 10 --start -6,10,0");
  EXPECT_EQ(blocked.status, 2);
  EXPECT_NE(blocked.out.find("\"status\": \"start_in_collision\""), std::string::npos)
      << blocked.out;
  EXPECT_EQ(lines(blocked.err), 1) << blocked.err;
  const Invocation unreachable = experiment("plan --world " + kWorlds +
                                            "narrow_gap.yaml --algorithm rrt --iterations 300 "
                                            "--margin 0.2");
  EXPECT_EQ(unreachable.status, 2);
  EXPECT_NE(unreachable.out.find("\"status\": \"goal_unreachable\""), std::string::npos)
      << unreachable.out;
  for (const auto& [args, name] : std::vector<std::pair<std::string, std::string>>{
           {" --algorithm rrt --iterations 0", "--iterations"},
           {" --algorithm rrt --step-length 0", "step_length"},
           {" --algorithm rrt --search-radius -2", "search_radius"},
           {" --algorithm bogus", "bogus"},
           {" --algorithm rrt --picture /tmp/x.gif", ".png or .svg"}}) {
    const Invocation run = experiment("plan" + world + args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_NE(run.err.find(name), std::string::npos) << run.err;
    EXPECT_EQ(lines(run.err), 1) << run.err;
  }
}

TEST(ExperimentCli, Table1RowsPerAlgorithmAndBudget) {
  const Invocation run = experiment("table1 --world " + kWorlds +
                                    "report_static_diagonal.yaml --seeds 2 --iterations 300,600");
  EXPECT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(lines(run.out), 4) << run.out;
  EXPECT_NE(run.out.find("\"algorithm\": \"rrt\", \"iterations\": 300, \"seeds\": 2"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("\"algorithm\": \"rrt_star\", \"iterations\": 600"), std::string::npos);
  EXPECT_NE(run.out.find("\"optimum_achievable\": 3"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("table1:"), std::string::npos) << "progress goes to stderr";
  EXPECT_EQ(
      experiment("table1 --world " + kWorlds + "report_static.yaml --iterations 600,300").status,
      2);
}

TEST(ExperimentCli, Table1WithOmplPrintsRatios) {
  const Invocation run =
      experiment("table1 --world " + kWorlds +
                 "report_static.yaml --seeds 1 --iterations 400 --algorithms rrt_star --with-ompl");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("\"ompl_planner\": \"RRTstar\""), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"time_ratio_vs_ompl\": "), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("\"time_ratio_vs_ompl\": null"), std::string::npos) << run.out;
  // OMPL is seeded per run too: the same command gives the same OMPL cost.
  const Invocation again =
      experiment("table1 --world " + kWorlds +
                 "report_static.yaml --seeds 1 --iterations 400 --algorithms rrt_star --with-ompl");
  const auto cost = [](const std::string& out) {
    const size_t at = out.find("\"ompl_cost_mean\": ");
    return out.substr(at, out.find(',', at) - at);
  };
  EXPECT_EQ(cost(again.out), cost(run.out));
}

TEST(ExperimentCli, SimBenchAndEpisodeContracts) {
  const Invocation bench =
      experiment("sim-bench --world " + kWorlds + "report.yaml --seconds 1 --physics-hz 240");
  EXPECT_EQ(bench.status, 0) << bench.err;
  EXPECT_EQ(bench.out.rfind("{\"sim_seconds\": 1", 0), 0u) << bench.out;
  EXPECT_NE(bench.out.find("\"real_time_factor\": "), std::string::npos);
  EXPECT_NE(bench.out.find("\"physics_hz\": 240"), std::string::npos);
  const Invocation episode = experiment("episode --world " + kWorlds +
                                        "report.yaml --seed 3 --max-sim-time 3 --latency zero");
  EXPECT_EQ(episode.status, 0) << episode.err;
  for (const char* key :
       {"\"reached_goal\": false", "\"collisions\": 0", "\"sim_time_s\": 3", "\"replans\": ",
        "\"replan_ms\": {\"median\": ", "\"replans_by_outcome\": {\"reused\": {\"replans\": "}) {
    EXPECT_NE(episode.out.find(key), std::string::npos) << key << " in " << episode.out;
  }
  for (const std::string& bad :
       {std::string("episode --world ") + kWorlds + "report.yaml --algorithm drrt_typo",
        std::string("episode --world ") + kWorlds + "report.yaml --latency sometimes",
        std::string("episode --world ") + kWorlds + "report.yaml --max-linear 0",
        std::string("episode --world ") + kWorlds + "report.yaml --reversal-time -1",
        std::string("episode --world ") + kWorlds + "report.yaml --slow-distance 1",
        std::string("episode --world ") + kWorlds + "report.yaml --accel-noise nan",
        std::string("sim-bench --world ") + kWorlds + "report.yaml --physics-hz 1"}) {
    const Invocation run = experiment(bad);
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_EQ(lines(run.err), 1) << run.err;
  }
}

TEST(ExperimentCli, EpisodeKnobsReachTheCore) {
  // Faster cruise, same seed, same 6 s: the robot gets farther (the knob is not ignored).
  const std::string base =
      "episode --world " + kWorlds + "report.yaml --seed 1 --max-sim-time 6 --latency zero";
  const auto length = [](const std::string& out) {
    const size_t at = out.find("\"path_length\": ");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 15));
  };
  const Invocation slow = experiment(base + " --max-linear 0.5");
  const Invocation fast = experiment(base + " --max-linear 1.0");
  ASSERT_EQ(slow.status, 0) << slow.err;
  ASSERT_EQ(fast.status, 0) << fast.err;
  EXPECT_GT(length(fast.out), length(slow.out) + 1.0) << slow.out << "\n" << fast.out;
}

TEST(ExperimentCli, SafetyPiecesTurnOffOneByOne) {
  // Modified RRT*, seed 7: the shortcuts change the episode (the flag is not ignored). A flag
  // takes no value.
  const std::string base = "episode --world " + kWorlds +
                           "report.yaml --seed 7 --algorithm modified_rrt_star --latency zero";
  const auto seconds = [](const std::string& out) {
    const size_t at = out.find("\"sim_time_s\": ");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 14));
  };
  const Invocation with = experiment(base);
  const Invocation without = experiment(base + " --no-shortcut");
  ASSERT_EQ(with.status, 0) << with.err;
  ASSERT_EQ(without.status, 0) << without.err;
  EXPECT_NE(seconds(without.out), seconds(with.out)) << with.out << "\n" << without.out;
  const Invocation valued = experiment(base + " --no-back-off yes");
  EXPECT_EQ(valued.status, 2);
  EXPECT_NE(valued.err.find("unexpected argument 'yes'"), std::string::npos) << valued.err;
  EXPECT_EQ(experiment(base + " --pursuit-only --max-sim-time 2").status, 0);
}

TEST(ExperimentCli, GoingOnOutOfALaneInsteadOfStoppingInIt) {
  // traffic.yaml seed 83 (doc/design.md, "Navigation: the supervisor's control cycle"): mid-way
  // across husky_obs_1's lane the path turns unsafe and no plan is found; stopping there, then
  // backing off along the lane, the robot was touched (one contact event, 93 s to the goal).
  // Driving on along its path, out of the lane ahead of the Husky, it is not.
  const Invocation run = experiment("episode --world " + kWorlds +
                                    "traffic.yaml --seed 83 --algorithm drrt --latency zero");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("\"reached_goal\": true, \"collisions\": 0,"), std::string::npos)
      << run.out << run.err;
}

namespace {

// The number after `"key": ` in a JSON line (NaN when the key is missing or null).
double field(const std::string& out, const std::string& key) {
  const std::string quoted = "\"" + key + "\": ";
  const size_t at = out.find(quoted);
  if (at == std::string::npos || out.compare(at + quoted.size(), 4, "null") == 0) return NAN;
  return std::stod(out.substr(at + quoted.size()));
}

}  // namespace

TEST(ExperimentCli, EpisodeReportsItsSafetyMargin) {
  // A free run to the goal: the margins are there and sane.
  const Invocation free_run =
      experiment("episode --world " + kWorlds + "short_crossing.yaml --seed 1 --latency zero");
  ASSERT_EQ(free_run.status, 0) << free_run.err;
  const double sim_time = field(free_run.out, "sim_time_s");
  EXPECT_GT(field(free_run.out, "min_clearance_m"), 0.0) << free_run.out;
  EXPECT_LT(field(free_run.out, "min_clearance_m"), 10.0) << free_run.out;
  EXPECT_GE(field(free_run.out, "min_clearance_time_s"), 0.0) << free_run.out;
  EXPECT_LE(field(free_run.out, "min_clearance_time_s"), sim_time) << free_run.out;
  EXPECT_GE(field(free_run.out, "time_within_0.3m_s"), 0.0) << free_run.out;
  EXPECT_LE(field(free_run.out, "time_within_0.3m_s"), sim_time) << free_run.out;
  EXPECT_EQ(free_run.out.find("\"min_clearance_obstacle\": \"\""), std::string::npos)
      << "names an obstacle: " << free_run.out;

  // A Husky at 3 m/s running over the robot's start: contacts, and a clearance of 0 to it.
  const std::string world = ::testing::TempDir() + "run_over.yaml";
  std::ofstream(world)
      << "format: 1\nname: run_over\n"
         "arena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}\n"
         "robot: {urdf: husky.urdf, start: [-8.0, 0.0, 0.0], goal: [8.0, 0.0, 0.0]}\n"
         "moving_obstacles:\n"
         "  - {name: m, urdf: husky.urdf, path: [[-8.0, 3.0], [-8.0, -9.0]], mode: patrol, "
         "speed: 3.0, drive: kinematic}\n";
  const Invocation crash =
      experiment("episode --world " + world + " --max-sim-time 3 --latency zero");
  ASSERT_EQ(crash.status, 0) << crash.err;
  EXPECT_GT(field(crash.out, "collisions"), 0.0) << crash.out;
  EXPECT_EQ(field(crash.out, "min_clearance_m"), 0.0) << crash.out;
  EXPECT_NE(crash.out.find("\"min_clearance_obstacle\": \"m\""), std::string::npos) << crash.out;
  EXPECT_GT(field(crash.out, "time_within_0.3m_s"), 0.0) << crash.out;
  EXPECT_LE(field(crash.out, "time_within_0.3m_s"), field(crash.out, "sim_time_s")) << crash.out;
}

// Two robots driving head-on along a corridor, each with its own supervisor that senses the other
// only through its laser: one JSON line each, both reached, no contact, each the other's nearest.
TEST(ExperimentCli, EpisodeWithTwoRobotsPrintsALineEach) {
  const std::string world = ::testing::TempDir() + "head_on.yaml";
  std::ofstream(world) << R"(format: 1
name: head_on
arena: {size: [20.0, 8.0], wall_thickness: 0.5, wall_height: 1.0}
robots:
  - {name: west, namespace: west, urdf: husky.urdf, start: [-6, 0, 0], goal: [8, 0, 0]}
  - {name: east, namespace: east, urdf: husky.urdf, start: [6, 0, 3.14], goal: [-8, 0, 0]}
)";
  const Invocation run =
      experiment("episode --world " + world + " --seed 2 --max-sim-time 60 --latency zero");
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(lines(run.out), 2) << run.out;
  const std::string west = run.out.substr(0, run.out.find('\n'));
  const std::string east = run.out.substr(west.size() + 1);
  EXPECT_EQ(west.rfind("{\"robot\": \"west\", \"namespace\": \"west\", ", 0), 0u) << west;
  EXPECT_EQ(east.rfind("{\"robot\": \"east\", \"namespace\": \"east\", ", 0), 0u) << east;
  for (const std::string& line : {west, east}) {
    EXPECT_NE(line.find("\"reached_goal\": true"), std::string::npos) << line;
    EXPECT_EQ(field(line, "collisions"), 0.0) << line;
    EXPECT_GT(field(line, "min_clearance_m"), 0.5) << line;
  }
  EXPECT_NE(west.find("\"min_clearance_obstacle\": \"east\""), std::string::npos) << west;
}

TEST(ExperimentCli, Table2RowsPerBudget) {
  const Invocation run =
      experiment("table2 --world " + kWorlds +
                 "report.yaml --seeds 1 --iterations 200,400 --max-sim-time 4 --latency zero");
  EXPECT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(lines(run.out), 4) << run.out;  // both algorithms by default, two budgets each
  for (const std::string algorithm : {"drrt", "modified_rrt_star"}) {
    EXPECT_NE(run.out.find("\"table\": 2, \"world\": \"report\", \"algorithm\": \"" + algorithm +
                           "\", \"iterations\": 400"),
              std::string::npos)
        << run.out;
  }
  EXPECT_NE(run.out.find("\"episodes_with_collisions\": "), std::string::npos);
  EXPECT_NE(run.out.find("\"min_clearance_m\": {\"min\": "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"time_within_0.3m_s\": {\"median\": "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"path_length_median\": "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"replan_ms_max\": "), std::string::npos) << run.out;
}

TEST(ExperimentCli, ReplayOfWhatIsNoBagIsOneLineAndExitTwo) {
  const std::string text = ::testing::TempDir() + "not_a_bag.bag";
  std::ofstream(text) << "format: 1\nname: not a bag\n";
  const std::string empty = ::testing::TempDir() + "empty.bag";
  std::ofstream(empty).flush();
  for (const std::string& args :
       {std::string("replay /nonexistent/run.bag"), "replay " + text, "replay " + empty,
        "replay " + ::testing::TempDir(), std::string("replay"), "replay " + text + " " + empty,
        "replay " + text + " --bogus 1", "replay " + text + " --seed -1"}) {
    expectUsageError(args);
  }
  EXPECT_NE(experiment("replay /nonexistent/run.bag").err.find("'/nonexistent/run.bag'"),
            std::string::npos);
}
