#include "field_reader.h"

#include <yaml-cpp/depthguard.h>

#include <fstream>
#include <sstream>

namespace rrt_replanner {

std::string readTextFile(const std::string& file) {
  std::ifstream stream(file);
  if (!stream) throw WorldFileError(file, 0, "(file)", "cannot open");
  std::stringstream text;
  text << stream.rdbuf();
  return text.str();
}

YAML::Node loadYaml(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::DeepRecursion& error) {
    // yaml-cpp's own message for this is "bad file".
    throw WorldFileError(
        file, error.mark.is_null() ? 1 : error.mark.line + 1, "(yaml)",
        "nested deeper than the YAML parser takes (" + std::to_string(error.depth()) + " levels)");
  } catch (const YAML::Exception& error) {
    throw WorldFileError(file, error.mark.is_null() ? 1 : error.mark.line + 1, "(yaml)", error.msg);
  }
  if (!root || root.IsNull()) throw WorldFileError(file, 1, "(file)", "is empty");
  return root;
}

}  // namespace rrt_replanner
