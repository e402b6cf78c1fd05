// table1's anytime measure on the command line: every planner, ours and OMPL's, in one short run;
// the OMPL planners' names checked; the curves drawn. Sane values, no timing assertions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "experiment_invocation.h"

namespace {

const std::vector<std::string> kOmplPlanners{"RRT",      "RRTstar", "InformedRRTstar", "BITstar",
                                             "ABITstar", "AITstar", "RRTConnect",      "RRTsharp"};

// The number after `"key": ` at or after `from` (NaN for null or a missing key).
double numberAfter(const std::string& line, const std::string& key, const size_t from = 0) {
  const size_t at = line.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  const char* value = line.c_str() + at + key.size() + 4;
  if (std::string(value, 4) == "null") return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(value, nullptr);
}

// The lines of `out` that contain `marker`.
std::vector<std::string> linesWith(const std::string& out, const std::string& marker) {
  std::vector<std::string> found;
  std::istringstream stream(out);
  for (std::string line; std::getline(stream, line);) {
    if (line.find(marker) != std::string::npos) found.push_back(line);
  }
  return found;
}

// A record's trace: [[time_ms, cost], ...].
std::vector<std::pair<double, double>> traceOf(const std::string& record) {
  std::vector<std::pair<double, double>> trace;
  size_t at = record.find("\"trace\": [") + 10;
  while (record.compare(at, 1, "[") == 0) {
    char* end = nullptr;
    const double time = std::strtod(record.c_str() + at + 1, &end);
    const double cost = std::strtod(end + 1, &end);
    trace.emplace_back(time, cost);
    at = static_cast<size_t>(end - record.c_str()) + 1;  // past "]"
    if (record.compare(at, 2, ", ") == 0) at += 2;
  }
  return trace;
}

// One row's times to the first solution and to each level, in that order: the quantile `name`
// of each (NaN where null).
std::vector<double> levelTimes(const std::string& row, const std::string& name) {
  std::vector<double> times;
  for (const char* key :
       {"time_to_first_ms", "time_to_1.10x_ms", "time_to_1.05x_ms", "time_to_1.02x_ms"}) {
    times.push_back(numberAfter(row, name, row.find(key)));
  }
  return times;
}

// The levels are ever harder: reached by no more seeds, and no sooner, than the one before.
void expectLevelsInOrder(const std::string& row, const long seeds) {
  const std::vector<double> reached = levelTimes(row, "reached");
  EXPECT_LE(reached[0], seeds) << row;
  for (const std::string quantile : {"min", "median", "max"}) {
    const std::vector<double> times = levelTimes(row, quantile);
    for (size_t i = 1; i < times.size(); ++i) {
      EXPECT_LE(reached[i], reached[i - 1]) << row;
      if (!std::isnan(times[i])) EXPECT_LE(times[i - 1], times[i]) << quantile << " in " << row;
    }
  }
}

// Times rise, costs fall and stay at or above the optimum's lower bound.
void expectSaneTrace(const std::string& record, const double lower_bound) {
  const std::vector<std::pair<double, double>> trace = traceOf(record);
  for (size_t i = 0; i < trace.size(); ++i) {
    EXPECT_GE(trace[i].second, lower_bound - 1e-9) << record;
    if (i > 0) {
      EXPECT_GE(trace[i].first, trace[i - 1].first) << record;
      EXPECT_LT(trace[i].second, trace[i - 1].second) << record;
    }
  }
}

}  // namespace

TEST(Table1Anytime, OmplPlannerNamesAndOptionsAreChecked) {
  const std::string table1 = "table1 --world " + kWorlds + "report_static.yaml --seeds 1";
  for (const auto& [args, reason] : std::vector<std::pair<std::string, std::string>>{
           {" --with-ompl --ompl-planners BITstar,FMTstar", "FMTstar"},
           {" --ompl-planners BITstar", "--with-ompl"},
           {" --measure speed", "speed"},
           {" --measure anytime --time-limit 0", "--time-limit"},
           {" --measure anytime --plot curves.gif", ".png or .svg"},
           {" --plot curves.png", "--measure anytime"}}) {
    const Invocation run = experiment(table1 + args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_NE(run.err.find(reason), std::string::npos) << run.err;
    EXPECT_EQ(lines(run.err), 1) << run.err;
  }
}

TEST(Table1Anytime, EveryPlannerGetsTheAnytimeFieldsAndThePlot) {
  const std::string png = ::testing::TempDir() + "anytime.png";
  std::remove(png.c_str());
  const long seeds = 2;
  const Invocation run =
      experiment("table1 --world " + kWorlds +
                 "report_static_diagonal.yaml --seeds 2 --measure anytime --time-limit 0.3"
                 " --algorithms rrt_star,informed_rrt_star --with-ompl --records --plot " +
                 png);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> rows = linesWith(run.out, "\"measure\": \"anytime\"");
  ASSERT_EQ(rows.size(), 2 + kOmplPlanners.size()) << run.out;
  const double lower_bound = numberAfter(rows[0], "optimum_lower_bound");
  ASSERT_GT(lower_bound, 0.0) << rows[0];
  for (const std::string& row : rows) {
    EXPECT_EQ(numberAfter(row, "seeds"), seeds) << row;
    expectLevelsInOrder(row, seeds);
    if (!std::isnan(numberAfter(row, "final_cost_min"))) {
      EXPECT_GE(numberAfter(row, "final_cost_min"), lower_bound - 1e-9) << row;
    }
  }
  for (const std::string& planner : kOmplPlanners) {
    const std::vector<std::string> records =
        linesWith(run.out, "\"planner\": \"" + planner + "\", \"library\": \"ompl\", \"seed\"");
    ASSERT_EQ(records.size(), 2u) << planner;
    for (const std::string& record : records) {
      expectSaneTrace(record, lower_bound);
      // OMPL checks its edges through our motion validator, and what it returns is free under
      // our checker's motion (turn on the spot, drive straight). Not always RRTsharp's: on
      // report_static.yaml 2 of 20 seeds' paths were not (the rows count them, paths_free).
      EXPECT_GT(numberAfter(record, "motion_checks"), 0) << record;
      if (planner != "RRTsharp") {
        EXPECT_NE(record.find("\"path_free\": true"), std::string::npos) << record;
      }
    }
  }
  const std::vector<std::string> ours = linesWith(run.out, "\"library\": \"ours\", \"seed\"");
  ASSERT_EQ(ours.size(), 4u) << run.out;
  for (const std::string& record : ours) {
    EXPECT_FALSE(traceOf(record).empty()) << "solved within the limit: " << record;
    expectSaneTrace(record, lower_bound);
  }
  EXPECT_EQ(linesWith(run.out, "\"measure\": \"anytime_curve\"").size(), rows.size());
  std::ifstream picture(png, std::ios::binary);
  char magic[8] = {};
  picture.read(magic, 8);
  EXPECT_EQ(std::string(magic, 8), "\x89PNG\r\n\x1a\n");
}

TEST(Table1Anytime, SvgPlotAndBudgetRecordsBesideTheRows) {
  const std::string svg = ::testing::TempDir() + "anytime.svg";
  std::remove(svg.c_str());
  const Invocation run = experiment("table1 --world " + kWorlds +
                                    "report_static.yaml --seeds 2 --iterations 300 --measure "
                                    "budget,anytime --time-limit 0.2 --algorithms rrt_star "
                                    "--records --plot " +
                                    svg);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(linesWith(run.out, "\"record\": \"budget\"").size(), 2u) << run.out;
  EXPECT_EQ(linesWith(run.out, "\"record\": \"anytime\"").size(), 2u) << run.out;
  ASSERT_EQ(linesWith(run.out, "\"measure\": \"budget\"").size(), 1u) << run.out;
  EXPECT_NE(run.out.find("\"measure\": \"budget\", \"world\": \"report_static\", \"algorithm\": "
                         "\"rrt_star\", \"iterations\": 300, \"seeds\": 2"),
            std::string::npos)
      << run.out;
  std::ifstream picture(svg);
  const std::string text((std::istreambuf_iterator<char>(picture)),
                         std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
}
