// Pictures like the report's Figures 3-8: the world, the tree, the path, the optimum reference,
// with a legend. PNG or SVG by the file's extension (cairo).
#pragma once

#include <string>
#include <vector>

#include "picture_surface.h"
#include "rrt_replanner/planning/tree.h"
#include "rrt_replanner/world/footprint.h"
#include "rrt_replanner/world/world.h"

namespace rrt_replanner::experiment {

struct PictureContent {
  const World* world{nullptr};
  const Tree* tree{nullptr};
  std::vector<Pose2> path;
  std::vector<Point2> reference;  // the achievable optimum's disk path, dashed
  Footprint footprint;            // drawn at the path's poses
  Pose2 start;
  Point2 goal;
  double goal_tolerance{0.5};
  std::vector<std::string> legend;
};

// Throws std::runtime_error naming the file if it cannot be written or has another extension.
void drawPicture(const PictureContent& content, const std::string& file);

}  // namespace rrt_replanner::experiment
