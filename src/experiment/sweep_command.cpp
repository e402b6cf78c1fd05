// experiment sweep and merge: a grid of episodes (batch_grid.h) over worlds, algorithms, values
// of episode options and seeds, in worker processes and in shards, and the rows summed from the
// records of the shards. launch_free_scripts/slurm_sweep.sh runs the shards as a Slurm job array.
#include <fstream>
#include <iostream>

#include "batch_grid.h"
#include "batch_merge.h"
#include "commands.h"
#include "episode_options.h"
#include "sweep.h"

namespace rrt_replanner::experiment {
namespace {

// The values of every "--set NAME=V1,V2" of `args`, taken out of them (the only option given
// more than once).
std::vector<GridAxis> takeAxes(std::vector<std::string>& args) {
  const std::set<std::string> allowed = withEpisodeOptions({"iterations"});
  std::vector<GridAxis> axes;
  std::vector<std::string> rest;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--set") {
      rest.push_back(args[i]);
      continue;
    }
    if (i + 1 >= args.size()) throw UsageError("option '--set' needs a value");
    const std::string& text = args[++i];
    const size_t equals = text.find('=');
    const std::string name = text.substr(0, equals);
    if (equals == std::string::npos || allowed.count(name) == 0) {
      throw UsageError("--set expects OPTION=V1,V2,... with OPTION iterations or an episode " +
                       std::string("option (margin, horizon, latency, ...), got '") + text + "'");
    }
    for (const GridAxis& axis : axes) {
      if (axis.option == name) throw UsageError("--set " + name + " given twice");
    }
    const Arguments values({"--" + name, text.substr(equals + 1)}, {name});
    axes.push_back(GridAxis{name, values.list(name)});
  }
  args = rest;
  return axes;
}

// The record lines of `stream`, each named FILE:LINE; blank lines skipped.
void readLines(std::istream& stream, const std::string& name, RecordLines& lines) {
  std::string text;
  for (long number = 1; std::getline(stream, text); ++number) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    lines.push_back({name + ":" + std::to_string(number), text});
  }
}

}  // namespace

int runSweep(const std::vector<std::string>& args) {
  std::vector<std::string> rest = args;
  GridSpec spec;
  spec.verb = "sweep";
  spec.axes = takeAxes(rest);
  const Arguments arguments(rest, batchVerbOptions({"worlds", "algorithms", "seeds"}),
                            batchVerbFlags());
  const BatchOptions batch = BatchOptions::read(arguments);
  spec.world_files = arguments.list("worlds");
  spec.algorithms = algorithmList(arguments, {"drrt", "modified_rrt_star"});
  spec.seeds = positiveCount(arguments.number("seeds", 20), "seeds");
  spec.episode_arguments = episodeArguments(rest);
  return runGrid(EpisodeGrid(spec), batch);
}

int runMerge(const std::vector<std::string>& args) {
  RecordLines lines;
  if (args.empty()) readLines(std::cin, "stdin", lines);
  for (const std::string& path : args) {
    if (path.rfind("--", 0) == 0) throw UsageError("unknown option '" + path + "'");
    std::ifstream file(path);
    if (!file) throw UsageError("cannot read '" + path + "'");
    readLines(file, path, lines);
  }
  for (const std::string& row : rowsFromRecords(lines)) std::cout << row << std::endl;
  return 0;
}

}  // namespace rrt_replanner::experiment
