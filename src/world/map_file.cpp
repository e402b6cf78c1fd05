#include "rrt_replanner/world/map_file.h"

#include <stb_image.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <set>

#include "field_reader.h"

namespace rrt_replanner {
namespace {

enum class PixelMode { kTrinary, kScale, kRaw };

// How the image's pixels become cells.
struct PixelRules {
  PixelMode mode{PixelMode::kTrinary};
  bool negate{false};
  double occupied_thresh{0.65};
  double free_thresh{0.196};
};

// What map_saver writes (its threshold_occupied and threshold_free, and the YAML's thresholds).
constexpr int kSavedOccupied = 65;
constexpr int kSavedFree = 25;
constexpr unsigned char kOccupiedPixel = 0, kFreePixel = 254, kUnknownPixel = 205;

struct ImageDeleter {
  void operator()(unsigned char* pixels) const { stbi_image_free(pixels); }
};

bool readNegate(const FieldReader& reader, const YAML::Node& node) {
  if (!node) return false;
  const std::string value = reader.text(node, "negate");
  if (value == "0" || value == "false") return false;
  if (value == "1" || value == "true") return true;
  reader.fail(node, "negate", "expected 0 or 1, got '" + value + "'");
}

double readThreshold(const FieldReader& reader, const YAML::Node& root, const std::string& key) {
  const YAML::Node node = reader.require(root, key, "");
  const double value = reader.number(node, key);
  if (value < 0.0 || value > 1.0) reader.fail(node, key, "must be between 0 and 1");
  return value;
}

PixelRules readPixelRules(const FieldReader& reader, const YAML::Node& root) {
  PixelRules rules;
  rules.negate = readNegate(reader, root["negate"]);
  rules.occupied_thresh = readThreshold(reader, root, "occupied_thresh");
  rules.free_thresh = readThreshold(reader, root, "free_thresh");
  if (!(rules.free_thresh < rules.occupied_thresh)) {
    reader.fail(root["free_thresh"], "free_thresh", "must be below occupied_thresh");
  }
  if (root["mode"]) {
    rules.mode = readChoice<PixelMode>(
        reader, root["mode"], "mode",
        {{"trinary", PixelMode::kTrinary}, {"scale", PixelMode::kScale}, {"raw", PixelMode::kRaw}});
  }
  return rules;
}

// The cell value of one pixel of `channels` bytes, or -2 for a raw value that is no occupancy.
int cellValue(const unsigned char* pixel, const int channels, const PixelRules& rules) {
  const bool has_alpha = channels == 2 || channels == 4;
  // map_server averages the alpha channel in with the colours in trinary mode.
  const int averaged = rules.mode == PixelMode::kTrinary || !has_alpha ? channels : channels - 1;
  double sum = 0.0;
  for (int k = 0; k < averaged; ++k) sum += pixel[k];
  double x = sum / averaged;
  if (rules.negate) x = 255.0 - x;
  if (rules.mode == PixelMode::kRaw) {
    const int value = static_cast<int>(x);
    if (value == 255) return -1;
    return value <= 100 ? value : -2;
  }
  const double p = (255.0 - x) / 255.0;
  if (p > rules.occupied_thresh) return 100;
  if (p < rules.free_thresh) return 0;
  if (rules.mode == PixelMode::kTrinary || (has_alpha && pixel[channels - 1] == 0)) return -1;
  const double ratio = (p - rules.free_thresh) / (rules.occupied_thresh - rules.free_thresh);
  return static_cast<int>(1 + 98 * ratio);
}

// The image as cells of `grid` (whose width and height it sets).
void readImage(const FieldReader& reader, const YAML::Node& node, const std::string& path,
               const PixelRules& rules, OccupancyGrid& grid) {
  int width = 0, height = 0, channels = 0;
  if (stbi_info(path.c_str(), &width, &height, &channels) == 0) {
    reader.fail(node, "image", "cannot read '" + path + "': " + stbi_failure_reason());
  }
  if (width > kMaxGridSide || height > kMaxGridSide ||
      static_cast<long>(width) * height > kMaxGridCells) {
    reader.fail(node, "image",
                "'" + path + "' is " + std::to_string(width) + " x " + std::to_string(height) +
                    " pixels, more than the " + std::to_string(kMaxGridCells) + " cells taken");
  }
  const std::unique_ptr<unsigned char, ImageDeleter> pixels(
      stbi_load(path.c_str(), &width, &height, &channels, 0));
  if (!pixels) reader.fail(node, "image", "cannot read '" + path + "': " + stbi_failure_reason());
  grid.width = width;
  grid.height = height;
  grid.cells.resize(static_cast<size_t>(width) * height);
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      const size_t pixel = static_cast<size_t>(row) * width + column;
      const int value = cellValue(pixels.get() + pixel * channels, channels, rules);
      if (value < -1) {
        reader.fail(node, "image",
                    "raw pixel (" + std::to_string(column) + ", " + std::to_string(row) +
                        ") is no occupancy (0..100, or 255 for unknown)");
      }
      grid.cells[static_cast<size_t>(height - 1 - row) * width + column] =
          static_cast<std::int8_t>(value);
    }
  }
}

std::string imagePath(const std::string& image, const std::string& yaml_file) {
  const std::filesystem::path path(image);
  if (path.is_absolute()) return image;
  return (std::filesystem::path(yaml_file).parent_path() / path).string();
}

unsigned char savedPixel(const std::int8_t value) {
  if (value >= kSavedOccupied) return kOccupiedPixel;
  if (value >= 0 && value <= kSavedFree) return kFreePixel;
  return kUnknownPixel;
}

}  // namespace

OccupancyGrid parseMapFile(const std::string& yaml_text, const std::string& yaml_file) {
  const FieldReader reader(yaml_file);
  const YAML::Node root = loadYaml(yaml_text, yaml_file);
  if (!root.IsMap()) reader.fail(root, "", "expected a map");
  // Keys map_server does not read are left alone (other tools add their own); a key given twice
  // is a mistake whichever one a reader takes.
  std::set<std::string> keys;
  for (const auto& entry : root) {
    if (!keys.insert(entry.first.Scalar()).second) {
      reader.fail(entry.first, entry.first.Scalar(), "duplicate key");
    }
  }
  OccupancyGrid grid;
  grid.resolution = reader.positive(reader.require(root, "resolution", ""), "resolution");
  const YAML::Node origin = reader.require(root, "origin", "");
  const std::vector<double> o = reader.numbers(origin, "origin", 3);
  grid.origin = Pose2{o[0], o[1], o[2]};
  const PixelRules rules = readPixelRules(reader, root);
  const YAML::Node image = reader.require(root, "image", "");
  readImage(reader, image, imagePath(reader.text(image, "image"), yaml_file), rules, grid);
  const std::string problem = gridProblem(grid);
  if (!problem.empty()) reader.fail(root, "(map)", problem);
  return grid;
}

OccupancyGrid loadMapFile(const std::string& yaml_file) {
  return parseMapFile(readTextFile(yaml_file), yaml_file);
}

void writeMapFile(const OccupancyGrid& grid, const std::string& yaml_file) {
  const std::filesystem::path image_path =
      std::filesystem::path(yaml_file).replace_extension(".pgm");
  std::ofstream image(image_path, std::ios::binary);
  image << "P5\n" << grid.width << " " << grid.height << "\n255\n";
  for (int row = grid.height - 1; row >= 0; --row) {
    for (int column = 0; column < grid.width; ++column) image.put(savedPixel(grid.at(column, row)));
  }
  if (!image.flush()) throw std::runtime_error("cannot write '" + image_path.string() + "'");
  std::ofstream yaml(yaml_file);
  yaml << std::setprecision(12) << "image: " << image_path.filename().string()
       << "\nresolution: " << grid.resolution << "\norigin: [" << grid.origin.x << ", "
       << grid.origin.y << ", " << grid.origin.yaw
       << "]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!yaml.flush()) throw std::runtime_error("cannot write '" + yaml_file + "'");
}

}  // namespace rrt_replanner
