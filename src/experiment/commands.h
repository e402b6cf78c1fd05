// The verbs of `experiment` (doc/design.md, "The experiment command line"). Each prints JSON lines
// on stdout and returns the process exit status; bad input throws (main prints one line).
#pragma once

#include <string>
#include <vector>

namespace rrt_replanner::experiment {

int runCheck(const std::vector<std::string>& args);
int runPlan(const std::vector<std::string>& args);
int runTable1(const std::vector<std::string>& args);
int runSimBench(const std::vector<std::string>& args);
int runEpisode(const std::vector<std::string>& args);
int runTable2(const std::vector<std::string>& args);
int runReplay(const std::vector<std::string>& args);
int runMap(const std::vector<std::string>& args);
int runSweep(const std::vector<std::string>& args);
int runMerge(const std::vector<std::string>& args);

}  // namespace rrt_replanner::experiment
