#include "recorded_config.h"

#include <ros/serialization.h>

#include <sstream>
#include <string>
#include <vector>

#include "arguments.h"

namespace rrt_replanner::experiment {
namespace {

// The field lines of a message definition ("float64 margin"), without comments and blank lines.
std::vector<std::string> fields(const std::string& definition) {
  std::vector<std::string> result;
  std::istringstream lines(definition);
  for (std::string line; std::getline(lines, line);) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string type, name;
    if (words >> type >> name) result.push_back(type + " " + name);
  }
  return result;
}

}  // namespace

rrt_replanner::PlannerConfig recordedConfig(const rosbag::MessageInstance& m) {
  using rrt_replanner::PlannerConfig;
  if (m.getMD5Sum() == ros::message_traits::MD5Sum<PlannerConfig>::value()) {
    return *m.instantiate<PlannerConfig>();
  }
  const std::vector<std::string> current =
      fields(ros::message_traits::Definition<PlannerConfig>::value());
  const std::vector<std::string> recorded = fields(m.getMessageDefinition());
  if (m.getDataType() != ros::message_traits::DataType<PlannerConfig>::value() ||
      recorded.size() > current.size() ||
      !std::equal(recorded.begin(), recorded.end(), current.begin())) {
    throw UsageError("replay: " + m.getTopic() + " carries " + m.getDataType() + " [" +
                     m.getMD5Sum() + "], no version of rrt_replanner/PlannerConfig");
  }
  // The fields it lacks are all strings or numbers of at most 8 bytes, which 8 zero bytes each
  // read as empty or zero.
  std::vector<uint8_t> bytes(m.size() + 8 * (current.size() - recorded.size()), 0);
  ros::serialization::OStream out(bytes.data(), m.size());
  m.write(out);
  ros::serialization::IStream in(bytes.data(), static_cast<uint32_t>(bytes.size()));
  PlannerConfig config;
  ros::serialization::deserialize(in, config);
  return config;
}

}  // namespace rrt_replanner::experiment
