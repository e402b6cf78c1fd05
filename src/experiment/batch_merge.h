// The rows of a grid of episodes summed from its records (batch_grid.h): what table2 and sweep
// print, and `experiment merge` from the records of shards. Refuses records that do not make up
// one whole grid: of different grids, a unit twice, units missing.
#pragma once

#include <string>
#include <vector>

namespace rrt_replanner::experiment {

struct RecordLine {
  std::string origin;  // where it came from, for the errors: "FILE:LINE" or the unit
  std::string text;
};
using RecordLines = std::vector<RecordLine>;

// One row per cell of the grid, in the cells' order; throws std::runtime_error (one line).
std::vector<std::string> rowsFromRecords(const RecordLines& lines);

}  // namespace rrt_replanner::experiment
