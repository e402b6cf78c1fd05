// experiment episode and table2: closed-loop episodes (episode_runner.h) and the report's Table 2
// (time to reach the goal at 1000, 2500 and 5000 iterations per plan) over seeds, with the
// safety margins' distribution over the episodes (each episode's least clearance and its time
// within 0.3 m of an obstacle). `episode` prints one JSON line per robot (with its "robot" and
// "namespace" first in a world of several); table2 counts each robot's episode as one. table2 is
// a grid of episodes (batch_grid.h): one world, its algorithms and budgets, and the seeds.
#include <iostream>

#include "arguments.h"
#include "batch_grid.h"
#include "commands.h"
#include "episode_options.h"
#include "episode_runner.h"
#include "episode_table.h"
#include "json_writer.h"
#include "rrt_replanner/world/world_loader.h"
#include "sweep.h"

namespace rrt_replanner::experiment {

int runEpisode(const std::vector<std::string>& args) {
  const Arguments arguments(args, withEpisodeOptions({"world", "algorithm", "iterations", "seed"}),
                            kEpisodeFlags);
  const World world = loadWorld(arguments.text("world"));
  EpisodeSettings settings;
  setAlgorithm(settings,
               arguments.has("algorithm") ? arguments.text("algorithm") : "modified_rrt_star");
  settings.supervisor.iterations =
      positiveCount(arguments.number("iterations", 1000), "iterations");
  settings.seed = static_cast<unsigned long>(arguments.number("seed", 0));
  readEpisodeOptions(arguments, settings);

  const std::vector<EpisodeResult> results = runEpisodeOnce(world, settings);
  for (size_t i = 0; i < results.size(); ++i) {
    JsonObject line;
    std::cout << episodeLine(line, world, results, i, settings).str() << std::endl;
  }
  return 0;
}

int runTable2(const std::vector<std::string>& args) {
  const Arguments arguments(args, batchVerbOptions({"world", "seeds", "iterations", "algorithms"}),
                            batchVerbFlags());
  const BatchOptions batch = BatchOptions::read(arguments);
  GridSpec spec;
  spec.verb = "table2";
  spec.world_files = {arguments.text("world")};
  spec.seeds = positiveCount(arguments.number("seeds", 20), "seeds");
  // The report's two (modified_informed_rrt_star on request).
  spec.algorithms = algorithmList(arguments, {"drrt", "modified_rrt_star"});
  GridAxis budgets{"iterations", {}};
  for (const long budget : iterationBudgets(arguments, Budgets::kSeparate)) {
    budgets.values.push_back(std::to_string(budget));
  }
  spec.axes = {budgets};
  spec.episode_arguments = episodeArguments(args);
  return runGrid(EpisodeGrid(spec), batch);
}

}  // namespace rrt_replanner::experiment
