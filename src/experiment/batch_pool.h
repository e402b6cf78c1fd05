// Units of work run in worker processes: `--jobs N` of the batch verbs (table2, sweep). Each
// worker is a fork of the command, with the worlds already loaded, that takes one unit at a time
// from its pipe and sends back the unit's output text; units go to whichever worker is free, and
// the outputs come back in the units' order, so what a command prints does not depend on N or on
// which unit finished first. Processes rather than threads: the cores keep state per planner and
// per simulation that was never meant to be shared, and the OMPL runs fork children of their own.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rrt_replanner::experiment {

struct BatchWork {
  std::function<std::string(size_t unit)> run;       // the unit's output (any text)
  std::function<std::string(size_t unit)> describe;  // the unit in an error or the progress
  std::string what;                                  // the batch, in the progress line
};

// work.run(unit) for each of `units` in `jobs` processes (jobs 1: in this process), the outputs
// in the order of `units`, the progress on stderr. A worker that fails (an exception, a crash, a
// signal) makes it throw std::runtime_error naming the unit; the other workers are killed then.
// Workers die with this process (Ctrl-C reaches them as well).
std::vector<std::string> runUnits(const std::vector<size_t>& units, long jobs,
                                  const BatchWork& work);

}  // namespace rrt_replanner::experiment
