#include "sweep.h"

#include <cmath>
#include <iostream>

namespace rrt_replanner::experiment {

std::vector<long> iterationBudgets(const Arguments& arguments, const Budgets budgets) {
  if (!arguments.has("iterations")) return {1000, 2500, 5000};
  std::vector<long> result;
  for (const std::string& item : arguments.list("iterations")) {
    const double value = parseNumber(item, "--iterations");
    if (budgets == Budgets::kSeparate) {
      result.push_back(positiveCount(value, "iterations"));
      continue;
    }
    if (!(value >= 1.0) || value != std::floor(value) ||
        (!result.empty() && value <= result.back())) {
      throw UsageError("--iterations expects increasing positive integers, got '" +
                       arguments.text("iterations") + "'");
    }
    result.push_back(static_cast<long>(value));
  }
  return result;
}

std::vector<std::string> algorithmList(const Arguments& arguments,
                                       const std::vector<std::string>& defaults) {
  return arguments.has("algorithms") ? arguments.list("algorithms") : defaults;
}

long positiveCount(const double value, const std::string& option) {
  if (!(value >= 1.0)) throw UsageError("--" + option + " must be positive");
  return static_cast<long>(value);
}

void forEachSeed(const std::string& what, const long seeds, const std::function<void(long)>& run) {
  for (long seed = 0; seed < seeds; ++seed) {
    run(seed);
    std::cerr << what << " seed " << seed + 1 << "/" << seeds << "\r" << std::flush;
  }
  std::cerr << std::endl;
}

}  // namespace rrt_replanner::experiment
