// A grid of closed-loop episodes, worlds x algorithms x values of episode options x seeds, run
// as units of work (batch_pool.h): table2 is one world's grid of algorithms and iteration
// budgets, sweep any grid. A unit is one (cell, seed): one episode, which prints one record line
// per robot: the episode's JSON as `experiment episode` prints it, with the grid's fingerprint,
// the unit, its cell and the fields that name the cell's row, and the exact figures a row is
// summed from (episode_table.h). Rows are always summed from records, whether they come from
// this process, from workers or from the files of shards (`experiment merge`).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "arguments.h"
#include "episode_runner.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner::experiment {

// An episode option and the values a grid gives it.
struct GridAxis {
  std::string option;  // without "--": iterations or one of withEpisodeOptions()
  std::vector<std::string> values;
};

struct GridSpec {
  std::string verb;  // "table2" (rows as the report's Table 2) or "sweep"
  std::vector<std::string> world_files;
  std::vector<std::string> algorithms;
  std::vector<GridAxis> axes;  // each cell takes one value of each, the last axis varying fastest
  long seeds{1};
  std::vector<std::string> episode_arguments;  // the episode options every cell shares
};

class EpisodeGrid {
 public:
  // Loads the worlds and checks every cell's options (UsageError for bad ones).
  explicit EpisodeGrid(GridSpec spec);

  const std::string& verb() const { return spec_.verb; }
  size_t units() const { return cells_.size() * static_cast<size_t>(spec_.seeds); }
  // The unit's record lines (one per robot), each ending with '\n'.
  std::string records(size_t unit) const;
  std::string describe(size_t unit) const;  // "traffic drrt iterations=1000 seed 3"

 private:
  struct Cell {
    size_t world;
    std::string algorithm;
    std::vector<std::string> values;  // one per axis
    std::string row;                  // the row's first fields, a JSON object
  };
  EpisodeSettings settings(const Cell& cell, long seed) const;
  std::string rowFields(const Cell& cell) const;
  std::string fingerprint() const;

  GridSpec spec_;
  std::vector<World> worlds_;
  std::vector<Cell> cells_;
  std::string id_;
};

// --jobs N, --shard K/N (K from 0, as SLURM_ARRAY_TASK_ID), --records.
struct BatchOptions {
  long jobs{1};
  long shard{0}, shards{1};
  bool records{false};  // print the records instead of the rows (always with --shard)

  static BatchOptions read(const Arguments& arguments);
};

// The options and the flags of a batch verb: its `own`, the episode options, --jobs, --shard,
// --records.
std::set<std::string> batchVerbOptions(std::set<std::string> own);
std::set<std::string> batchVerbFlags();

// Runs the units of `grid` that `options` picks and prints their records or the rows.
int runGrid(const EpisodeGrid& grid, const BatchOptions& options);

}  // namespace rrt_replanner::experiment
