// Summary statistics as the verbs' JSON fields: flat ("cost_mean", "cost_sd") in table rows,
// nested ({"median", "p99"}) where a quantity has several quantiles.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "json_writer.h"
#include "statistics.h"

namespace rrt_replanner::experiment {

enum class Statistic { kMean, kSd, kMedian, kMin, kMax };

// PREFIX_mean, PREFIX_sd, PREFIX_median, PREFIX_min, PREFIX_max of `summary`, those named, in
// the order named.
JsonObject& addStatistics(JsonObject& row, const std::string& prefix, const Summary& summary,
                          std::initializer_list<Statistic> statistics);

// {"NAME": the p-quantile of `values`, ...} for each (NAME, p), in that order.
std::string quantilesJson(const std::vector<double>& values,
                          std::initializer_list<std::pair<const char*, double>> quantiles);

}  // namespace rrt_replanner::experiment
