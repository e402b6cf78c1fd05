// Strict loading of world files (YAML, format 1). Nothing is guessed: an unknown key, a missing
// field, a wrong type, a non-finite number, a non-positive size, a start or goal outside the arena
// or inside a block, a path with fewer than two points, ... is a WorldFileError.
#pragma once

#include <stdexcept>
#include <string>

#include "rrt_replanner/world/world.h"

namespace rrt_replanner {

// One line: "<file>:<line>: <field>: <what is wrong>", with control characters escaped (\n).
class WorldFileError : public std::runtime_error {
 public:
  WorldFileError(const std::string& file, int line, const std::string& field,
                 const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

// Loads and validates a world file. Relative URDF names resolve against urdfDirectory().
World loadWorld(const std::string& file);

// The same from YAML text; `file` only names the source in errors and in World::source_file.
World parseWorld(const std::string& yaml_text, const std::string& file);

// The folder relative URDF names resolve against: $RRT_REPLANNER_URDF_DIR when set, else the
// urdf/ folder of the package's share directory (package_share.h).
std::string urdfDirectory();

}  // namespace rrt_replanner
