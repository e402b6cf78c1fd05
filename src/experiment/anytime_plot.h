// The anytime curves as a plot: median best cost against time (log axis), one colour per planner
// (OMPL's dashed), the achievable optimum and its last anytime level as horizontal lines, a
// legend. PNG or SVG by the file's extension (cairo).
#pragma once

#include <string>
#include <vector>

#include "anytime.h"

namespace rrt_replanner::experiment {

struct AnytimePlot {
  std::string title;
  std::vector<AnytimeCurve> curves;  // all over the same times
  double achievable{0.0};            // m: the achievable optimum
};

// Throws std::runtime_error naming the file if it cannot be written or has another extension.
void drawAnytimePlot(const AnytimePlot& plot, const std::string& file);

}  // namespace rrt_replanner::experiment
