#include "arguments.h"

#include <cmath>
#include <sstream>

namespace rrt_replanner::experiment {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& allowed,
                     const std::set<std::string>& flags) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "'");
    const std::string name = arg.substr(2);
    if (flags.count(name) > 0) {
      if (!flags_.insert(name).second) throw UsageError("option '" + arg + "' given twice");
      continue;
    }
    if (allowed.count(name) == 0) throw UsageError("unknown option '" + arg + "'");
    if (i + 1 >= args.size()) throw UsageError("option '" + arg + "' needs a value");
    if (!values_.emplace(name, args[++i]).second) {
      throw UsageError("option '" + arg + "' given twice");
    }
  }
}

std::string Arguments::text(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("missing option --" + name);
  return it->second;
}

double Arguments::number(const std::string& name) const {
  return parseNumber(text(name), "--" + name);
}

double Arguments::number(const std::string& name, const double fallback) const {
  return has(name) ? number(name) : fallback;
}

std::vector<double> Arguments::numbers(const std::string& name, const size_t count) const {
  const std::string value = text(name);
  std::vector<double> result;
  std::stringstream stream(value);
  std::string item;
  while (std::getline(stream, item, ',')) result.push_back(parseNumber(item, "--" + name));
  if (result.size() != count || (!value.empty() && value.back() == ',')) {
    throw UsageError("--" + name + " expects " + std::to_string(count) +
                     " comma-separated numbers, got '" + value + "'");
  }
  return result;
}

std::vector<std::string> Arguments::list(const std::string& name) const {
  const std::string value = text(name);
  std::vector<std::string> items;
  std::stringstream stream(value);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item.empty()) throw UsageError("--" + name + ": empty item in '" + value + "'");
    items.push_back(item);
  }
  if (items.empty() || value.back() == ',') {
    throw UsageError("--" + name + ": empty item in '" + value + "'");
  }
  return items;
}

Pose2 Arguments::pose(const std::string& name) const {
  const std::vector<double> v = numbers(name, 3);
  return Pose2{v[0], v[1], v[2]};
}

double parseNumber(const std::string& text, const std::string& what) {
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw UsageError(what + ": expected a number, got '" + text + "'");
  }
  if (!std::isfinite(value)) throw UsageError(what + ": must be finite, got '" + text + "'");
  return value;
}

}  // namespace rrt_replanner::experiment
