#include "statistics_json.h"

namespace rrt_replanner::experiment {

namespace {

// The field's name after the prefix, and its value.
std::pair<const char*, double> field(const Statistic statistic, const Summary& s) {
  switch (statistic) {
    case Statistic::kMean:
      return {"_mean", s.mean};
    case Statistic::kSd:
      return {"_sd", s.sd};
    case Statistic::kMedian:
      return {"_median", s.median};
    case Statistic::kMin:
      return {"_min", s.min};
    case Statistic::kMax:
      return {"_max", s.max};
  }
  return {"", 0.0};
}

}  // namespace

JsonObject& addStatistics(JsonObject& row, const std::string& prefix, const Summary& summary,
                          const std::initializer_list<Statistic> statistics) {
  for (const Statistic statistic : statistics) {
    const auto [suffix, value] = field(statistic, summary);
    row.add(prefix + suffix, value);
  }
  return row;
}

std::string quantilesJson(const std::vector<double>& values,
                          const std::initializer_list<std::pair<const char*, double>> quantiles) {
  JsonObject json;
  for (const auto& [name, p] : quantiles) json.add(name, quantile(values, p));
  return json.str();
}

}  // namespace rrt_replanner::experiment
