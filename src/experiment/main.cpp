// experiment: the package's cores without a ROS master, for reproducible checks, tables and
// benchmarks. Contract: DESIGN.md, "experiment command line".
#include <iostream>
#include <string>
#include <vector>

#include "arguments.h"
#include "commands.h"

namespace {

const char* const kUsage = R"(usage: experiment <verb> --world FILE [options]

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
    std::cerr << "experiment: unknown verb '" << verb << "' (see experiment --help)" << std::endl;
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "experiment: " << error.what() << std::endl;
    return 2;
  }
}
