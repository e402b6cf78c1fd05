// Command-line options of `experiment`: `--name value` pairs after the verb, each option at most
// once, every option known to the verb. Bad input throws UsageError with a one-line reason.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrt_replanner/world/geometry.h"

namespace rrt_replanner::experiment {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  // args: what follows the verb. `allowed`: option names without the leading "--"; `flags`:
  // options that take no value.
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& allowed,
            const std::set<std::string>& flags = {});

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::string text(const std::string& name) const;  // throws if missing
  double number(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  Pose2 pose(const std::string& name) const;                                 // "x,y,yaw"
  std::vector<double> numbers(const std::string& name, size_t count) const;  // "a,b,..."
  std::vector<std::string> list(const std::string& name) const;              // "a,b,..."

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

// Parses a finite number; `what` names it in the error.
double parseNumber(const std::string& text, const std::string& what);

}  // namespace rrt_replanner::experiment
