// Summary statistics for the tables: mean, sample standard deviation, median, percentiles.
#pragma once

#include <vector>

namespace rrt_replanner::experiment {

struct Summary {
  int count{0};
  double mean{0.0};
  double sd{0.0};  // sample standard deviation (n - 1); 0 for fewer than two values
  double median{0.0};
  double min{0.0};
  double max{0.0};
};

// NaN fields for an empty set.
Summary summarize(std::vector<double> values);

// The p-quantile (0..1) by linear interpolation; NaN for an empty set. Infinite values sort last:
// a quantile that touches +infinity is +infinity (a run that never got there).
double quantile(std::vector<double> values, double p);

}  // namespace rrt_replanner::experiment
