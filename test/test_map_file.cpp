// map_server map files (YAML and image) and world files that take their static world from one.
#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rrt_replanner/world/map_file.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;
namespace fs = std::filesystem;

namespace {

const std::string kWorlds = std::string(RRT_REPLANNER_SOURCE_DIR) + "/worlds/";

class MapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rrt_replanner_maps_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // A YAML naming `image`, with the given extra lines.
  std::string yaml(const std::string& image, const std::string& extra = "") const {
    return write("map.yaml", "image: " + image +
                                 "\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\n"
                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
                                 extra);
  }
  // The one-line error loading `file`, which must name it.
  std::string errorOf(const std::string& file) const {
    try {
      loadMapFile(file);
    } catch (const WorldFileError& error) {
      const std::string what = error.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(what.rfind(file, 0), 0u) << what;
      return what;
    }
    ADD_FAILURE() << "loaded " << file;
    return "";
  }

  fs::path dir_;
};

}  // namespace

TEST_F(MapFile, WrittenMapsReadBackCellForCell) {
  OccupancyGrid grid;
  grid.resolution = 0.05;
  grid.origin = Pose2{-3.0, 4.5, 0.0};
  grid.width = 7;
  grid.height = 4;
  grid.cells = {0, 0, 100, 100, -1, 0, 0,   0,   100, 0, 0, 0, -1, -1,
                0, 0, 0,   0,   0,  0, 100, 100, 100, 0, 0, 0, 0,  0};
  const std::string file = (dir_ / "out.yaml").string();
  writeMapFile(grid, file);
  EXPECT_TRUE(fs::exists(dir_ / "out.pgm"));
  const OccupancyGrid back = loadMapFile(file);
  EXPECT_EQ(back.width, grid.width);
  EXPECT_EQ(back.height, grid.height);
  EXPECT_DOUBLE_EQ(back.resolution, grid.resolution);
  EXPECT_DOUBLE_EQ(back.origin.x, grid.origin.x);
  EXPECT_DOUBLE_EQ(back.origin.y, grid.origin.y);
  EXPECT_EQ(back.cells, grid.cells);
}

TEST_F(MapFile, PngPixelsFollowTheModes) {
  // One row, RGBA: black, white, mid grey, transparent mid grey.
  const unsigned char pixels[16] = {0,   0,   0,   255, 255, 255, 255, 255,
                                    128, 128, 128, 255, 128, 128, 128, 0};
  ASSERT_NE(stbi_write_png((dir_ / "map.png").c_str(), 4, 1, 4, pixels, 16), 0);
  EXPECT_EQ(loadMapFile(yaml("map.png", "mode: scale\n")).cells,
            (std::vector<std::int8_t>{100, 0, 66, -1}));
  // Trinary averages the alpha channel in, as map_server does.
  EXPECT_EQ(loadMapFile(yaml("map.png")).cells, (std::vector<std::int8_t>{100, 0, -1, -1}));
  EXPECT_EQ(loadMapFile(yaml("map.png", "mode: scale\nnegate: 1\n")).cells,
            (std::vector<std::int8_t>{0, 100, 67, -1}));
}

TEST_F(MapFile, RawPixelsAreTheCells) {
  write("raw.pgm", std::string("P5\n3 1\n255\n") + '\x00' + '\x64' + '\xff');
  EXPECT_EQ(loadMapFile(yaml("raw.pgm", "mode: raw\n")).cells,
            (std::vector<std::int8_t>{0, 100, -1}));
  write("raw.pgm", std::string("P5\n1 1\n255\n") + '\x80');
  EXPECT_NE(errorOf(yaml("raw.pgm", "mode: raw\n")).find("no occupancy"), std::string::npos);
}

TEST_F(MapFile, BadFilesAreOneLineErrors) {
  write("ok.pgm", std::string("P5\n1 1\n255\n") + '\xfe');
  EXPECT_NE(errorOf(write("map.yaml", "image: ok.pgm\n")).find("missing field"), std::string::npos);
  EXPECT_NE(errorOf(yaml("nothere.pgm")).find("cannot read"), std::string::npos);
  write("junk.pgm", "this is no image");
  EXPECT_NE(errorOf(yaml("junk.pgm")).find("cannot read"), std::string::npos);
  EXPECT_NE(errorOf(write("map.yaml",
                          "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                          "occupied_thresh: 1.5\nfree_thresh: 0.1\n"))
                .find("between 0 and 1"),
            std::string::npos);
  EXPECT_NE(errorOf(write("map.yaml",
                          "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                          "occupied_thresh: 0.2\nfree_thresh: 0.3\n"))
                .find("below occupied_thresh"),
            std::string::npos);
  EXPECT_NE(errorOf(yaml("ok.pgm", "mode: fancy\n")).find("'trinary'"), std::string::npos);
  EXPECT_NE(errorOf(yaml("ok.pgm", "negate: 2\n")).find("negate"), std::string::npos);
  EXPECT_NE(errorOf(yaml("ok.pgm", "resolution: 0.2\n")).find("duplicate"), std::string::npos);
  // A header that promises more pixels than anyone should decode: refused before decoding.
  write("huge.pgm", "P5\n100000 100000\n255\n");
  EXPECT_NE(errorOf(yaml("huge.pgm")).find("more than"), std::string::npos);
  EXPECT_NE(errorOf(write("map.yaml", "[1, 2]\n")).find("expected a map"), std::string::npos);
}

TEST_F(MapFile, AWorldTakesItsStaticWorldFromAMap) {
  const World world = loadWorld(kWorlds + "report.yaml");
  writeMapFile(rasterise(world, 0.05), (dir_ / "report.yaml").string());
  std::ifstream source(kWorlds + "report.yaml");
  std::string text((std::istreambuf_iterator<char>(source)), std::istreambuf_iterator<char>());
  const size_t arena = text.find("arena:");
  text.replace(arena, text.find('\n', arena) - arena, "map: {file: report.yaml, unknown: free}");
  const size_t blocks = text.find("blocks:");
  text.erase(blocks, text.find("moving_obstacles:") - blocks);
  const World on_map = loadWorld(write("world.yaml", text));
  EXPECT_EQ(on_map.blocks.size(), 4u + world.blocks.size());
  EXPECT_EQ(on_map.moving_obstacles.size(), world.moving_obstacles.size());
  EXPECT_DOUBLE_EQ(on_map.robot().start.x, world.robot().start.x);
  const Box2 interior = on_map.arena.interior();
  EXPECT_NEAR(interior.min_x, -15.5, 1e-9);
  EXPECT_NEAR(interior.max_y, 15.5, 1e-9);

  // The map or the arena and blocks, never both; a bad map file is named.
  try {
    loadWorld(write("both.yaml", text + "blocks: []\n"));
    ADD_FAILURE() << "loaded a world with a map and blocks";
  } catch (const WorldFileError& error) {
    EXPECT_EQ(error.field(), "blocks") << error.what();
  }
  fs::remove(dir_ / "report.pgm");
  try {
    loadWorld((dir_ / "world.yaml").string());
    ADD_FAILURE() << "loaded a world without its map's image";
  } catch (const WorldFileError& error) {
    EXPECT_EQ(error.field(), "map.file") << error.what();
    EXPECT_NE(std::string(error.what()).find("report.pgm"), std::string::npos) << error.what();
  }
}
