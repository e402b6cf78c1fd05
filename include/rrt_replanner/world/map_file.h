// map_server's map files: a YAML file (image, resolution, origin [x, y, yaw], negate,
// occupied_thresh, free_thresh, mode trinary / scale / raw) and the image it names, relative to
// the YAML's folder (PGM or PNG, read with stb_image). Pixels become cells as map_server makes
// them: the mean of the pixel's channels x (negated when asked) gives p = (255 - x) / 255;
// p > occupied_thresh is 100, p < free_thresh is 0, anything between is -1 (trinary) or scaled
// into 1..99 (scale, where a transparent pixel is -1); raw takes x itself (255 unknown). The
// image's top row is the grid's last.
//
// Every problem (a missing key, an unreadable image, thresholds out of range, an image too
// large, ...) is a WorldFileError naming the YAML file, the line and the key.
#pragma once

#include <string>

#include "rrt_replanner/world/occupancy_grid.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner {

OccupancyGrid loadMapFile(const std::string& yaml_file);

// The same from the YAML's text; the image is looked up next to `yaml_file`.
OccupancyGrid parseMapFile(const std::string& yaml_text, const std::string& yaml_file);

// Writes the grid as map_saver does: `yaml_file` and, next to it, a PGM of the same stem (0 for
// occupied, 254 free, 205 unknown; thresholds 0.65 and 0.196). Throws std::runtime_error when a
// file cannot be written.
void writeMapFile(const OccupancyGrid& grid, const std::string& yaml_file);

}  // namespace rrt_replanner
