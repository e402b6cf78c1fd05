// Seeded mutation fuzzing of the world loader, the URDF loader and the map file loader (its YAML
// and its image), from the package's own worlds and URDF and a map made from one of them. Every
// mutated input must either load into something sane or be rejected with the loader's documented
// exception and a one-line message; no crash, no hang, no other exception.
//
// RRT_REPLANNER_FUZZ_INPUTS sets the number of inputs per loader (default kDefaultInputs) and
// RRT_REPLANNER_FUZZ_SEED the seed; a failing input is written to the test's temporary folder.
#include <console_bridge/console.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <typeinfo>

#include <time.h>

#include "fuzz/input_watchdog.h"
#include "fuzz/text_mutator.h"
#include "rrt_replanner/world/map_file.h"
#include "rrt_replanner/world/urdf_footprint.h"
#include "rrt_replanner/world/urdf_robot.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;
using rrt_replanner::testing::InputWatchdog;
using rrt_replanner::testing::MutatedInput;
using rrt_replanner::testing::Syntax;
using rrt_replanner::testing::TextMutator;

namespace {

const std::string kSourceDir = RRT_REPLANNER_SOURCE_DIR;
constexpr size_t kDefaultInputs = 10000;  // per loader; the full run is 50000 each
constexpr uint64_t kDefaultSeed = 20261216;
// An input taking more CPU time than this fails the test (CPU time, so that a busy machine does
// not fail it); one still running after kHangLimit of wall time aborts it.
constexpr double kSlowInputSeconds = 5.0;
constexpr std::chrono::milliseconds kHangLimit{60000};
constexpr size_t kMaxReportedFailures = 10;

// CPU time of the calling thread, in seconds.
double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

uint64_t environmentNumber(const char* name, const uint64_t fallback) {
  const char* text = std::getenv(name);
  return text == nullptr || text[0] == '\0' ? fallback : std::stoull(text);
}

std::string readFile(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream text;
  text << stream.rdbuf();
  return text.str();
}

std::vector<TextMutator::CorpusFile> corpus(const std::string& folder, const std::string& ext) {
  std::vector<TextMutator::CorpusFile> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ext) {
      files.push_back({entry.path().filename().string(), readFile(entry.path().string())});
    }
  }
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  return files;
}

bool finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// "" when the footprint is a usable rectangle, else what is wrong with it.
std::string footprintProblem(const Footprint& f) {
  if (!finite({f.min_x, f.max_x, f.min_y, f.max_y, f.min_z, f.max_z})) return "non-finite";
  if (!(f.length() > 0.0 && f.width() > 0.0)) return "empty";
  return "";
}

// "" when the message is one non-empty line, else what is wrong with it.
std::string messageProblem(const std::string& message) {
  if (message.empty()) return "empty error message";
  if (message.find_first_of("\n\r") != std::string::npos) return "multi-line error message";
  return "";
}

// What the inputs did. `check` of one input returns "" or the broken promise.
struct FuzzTally {
  size_t inputs{0};
  size_t loaded{0};
  size_t rejected{0};
  size_t rejected_by_parser{0};               // YAML or XML syntax, before the loader's own checks
  std::chrono::duration<double> total{0};     // in the loader
  std::chrono::duration<double> mutating{0};  // making the inputs
  double slowest_cpu_seconds{0.0};
  std::string slowest_recipe;
  std::string slowest_text;  // written to the temporary folder, for timing it alone
  size_t failures{0};
};

void runFuzz(const std::string& label, const TextMutator& mutator, const size_t count,
             const uint64_t seed, FuzzTally& tally,
             const std::function<std::string(const std::string&, FuzzTally&)>& check) {
  const std::string dump_prefix = ::testing::TempDir() + "loader_fuzz_" + label;
  InputWatchdog watchdog(kHangLimit, dump_prefix + "_hang.txt");
  std::mt19937_64 rng(seed);
  for (size_t i = 0; i < count; ++i) {
    const auto mutate_start = std::chrono::steady_clock::now();
    const MutatedInput input = mutator.next(rng);
    const auto start = std::chrono::steady_clock::now();
    tally.mutating += start - mutate_start;
    const double cpu_start = threadCpuSeconds();
    watchdog.arm(input.text, input.recipe);
    const std::string problem = check(input.text, tally);
    watchdog.disarm();
    const double cpu = threadCpuSeconds() - cpu_start;
    ++tally.inputs;
    tally.total += std::chrono::steady_clock::now() - start;
    if (cpu > tally.slowest_cpu_seconds) {
      tally.slowest_cpu_seconds = cpu;
      tally.slowest_recipe = input.recipe;
      tally.slowest_text = input.text;
    }
    if (problem.empty() && cpu < kSlowInputSeconds) continue;
    if (++tally.failures > kMaxReportedFailures) continue;
    const std::string dump = dump_prefix + "_" + std::to_string(i) + ".txt";
    std::ofstream(dump, std::ios::binary) << input.text;
    ADD_FAILURE() << label << " input " << i << " (" << input.recipe << "), written to " << dump
                  << ": "
                  << (problem.empty() ? "took " + std::to_string(cpu) + " s of CPU" : problem);
  }
  std::ofstream(dump_prefix + "_slowest.txt", std::ios::binary) << tally.slowest_text;
  std::cout << label << ": " << tally.inputs << " inputs in " << tally.total.count() << " s (and "
            << tally.mutating.count() << " s to make them), " << tally.loaded << " loaded, "
            << tally.rejected << " rejected (" << tally.rejected_by_parser
            << " by the parser), slowest " << 1e3 * tally.slowest_cpu_seconds << " ms of CPU ("
            << tally.slowest_recipe << ")" << std::endl;
}

std::string checkWorld(const std::string& text, FuzzTally& tally) {
  try {
    const World world = parseWorld(text, "fuzz.yaml");
    ++tally.loaded;
    if (!(world.arena.size_x > 0.0 && world.arena.size_y > 0.0)) return "loaded an empty arena";
    if (world.robots.empty()) return "loaded a world without a robot";
    std::set<std::string> namespaces;
    for (const RobotSpec& robot : world.robots) {
      const std::string problem = footprintProblem(robot.footprint);
      if (!problem.empty()) return "loaded a robot footprint that is " + problem;
      if (robot.name.empty()) return "loaded a robot without a name";
      if (!namespaces.insert(robot.ns).second) return "loaded two robots in one namespace";
      if (!finite({robot.start.x, robot.start.y, robot.start.yaw, robot.goal.x, robot.goal.y})) {
        return "loaded a robot with a non-finite start or goal";
      }
    }
    for (const MovingObstacle& obstacle : world.moving_obstacles) {
      const std::string problem = footprintProblem(obstacle.footprint);
      if (!problem.empty()) return "loaded an obstacle footprint that is " + problem;
      if (!obstacle.trajectory) return "loaded an obstacle without a trajectory";
      const double period = obstacle.trajectory->period();
      if (!(std::isfinite(period) && period > 0.0)) {
        return "loaded an obstacle whose trajectory has a period of " + std::to_string(period);
      }
      const Pose2 pose = obstacle.trajectory->pose(0.5 * period);
      if (!finite({pose.x, pose.y, pose.yaw})) return "loaded an obstacle with a non-finite pose";
    }
    return "";
  } catch (const WorldFileError& error) {
    ++tally.rejected;
    if (error.field() == "(yaml)") ++tally.rejected_by_parser;
    const std::string prefix = "fuzz.yaml:" + std::to_string(error.line()) + ": ";
    if (std::string(error.what()).rfind(prefix, 0) != 0) {
      return std::string("message does not start with the file and line: ") + error.what();
    }
    const std::string problem = messageProblem(error.what());
    return problem.empty() ? "" : problem + ": " + error.what();
  } catch (const std::exception& error) {
    return std::string("threw ") + typeid(error).name() + ": " + error.what();
  } catch (...) {
    return "threw something that is not a std::exception";
  }
}

std::string checkUrdf(const std::string& text, FuzzTally& tally) {
  try {
    const UrdfRobot robot = parseUrdfRobot(text, "fuzz.urdf");
    if (robot.link("base_link") == nullptr) return "loaded a robot without base_link";
    const Footprint footprint = footprintOf(robot);
    ++tally.loaded;
    const std::string problem = footprintProblem(footprint);
    return problem.empty() ? "" : "loaded a footprint that is " + problem;
  } catch (const std::runtime_error& error) {
    ++tally.rejected;
    if (std::string(error.what()).rfind("cannot parse", 0) == 0) ++tally.rejected_by_parser;
    const std::string problem = messageProblem(error.what());
    return problem.empty() ? "" : problem + ": " + error.what();
  } catch (const std::exception& error) {
    return std::string("threw ") + typeid(error).name() + ": " + error.what();
  } catch (...) {
    return "threw something that is not a std::exception";
  }
}

// A map file's loader: a grid it loads becomes a static map; a rejection is a WorldFileError that
// starts with `yaml_file` and its line, on one line.
std::string checkMap(const std::string& yaml_text, const std::string& yaml_file, FuzzTally& tally) {
  try {
    const StaticMap map = staticMapFromGrid(parseMapFile(yaml_text, yaml_file), GridRules{}, 1.0);
    ++tally.loaded;
    if (!(map.arena.size_x > 0.0 && map.arena.size_y > 0.0)) return "loaded an empty map";
    return "";
  } catch (const WorldFileError& error) {
    ++tally.rejected;
    if (error.field() == "(yaml)") ++tally.rejected_by_parser;
    if (std::string(error.what()).rfind(yaml_file + ":" + std::to_string(error.line()) + ": ", 0) !=
        0) {
      return std::string("message does not start with the file and line: ") + error.what();
    }
    const std::string problem = messageProblem(error.what());
    return problem.empty() ? "" : problem + ": " + error.what();
  } catch (const std::exception& error) {
    return std::string("threw ") + typeid(error).name() + ": " + error.what();
  }
}

// A folder with map.pgm (short_crossing.yaml at 0.2 m) and map YAMLs naming it in each mode.
class MapCorpus {
 public:
  MapCorpus() : dir_(::testing::TempDir() + "loader_fuzz_maps") {
    std::filesystem::create_directories(dir_);
    writeMapFile(rasterise(loadWorld(kSourceDir + "/worlds/short_crossing.yaml"), 0.2),
                 dir_ + "/map.yaml");
    const std::string yaml = readFile(dir_ + "/map.yaml");
    yamls_ = {{"map.yaml", yaml},
              {"scale.yaml", yaml + "mode: scale\n"},
              {"raw_negated.yaml", yaml + "mode: raw\nnegate: 1\n"}};
  }
  const std::string& dir() const { return dir_; }
  const std::vector<TextMutator::CorpusFile>& yamls() const { return yamls_; }

 private:
  std::string dir_;
  std::vector<TextMutator::CorpusFile> yamls_;
};

// urdfdom reports every parse problem on the console too: thousands of lines for the fuzz.
class QuietUrdfParser {
 public:
  QuietUrdfParser() : previous_(console_bridge::getLogLevel()) {
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  }
  ~QuietUrdfParser() { console_bridge::setLogLevel(previous_); }

 private:
  const console_bridge::LogLevel previous_;
};

size_t inputCount() { return environmentNumber("RRT_REPLANNER_FUZZ_INPUTS", kDefaultInputs); }
uint64_t seed() { return environmentNumber("RRT_REPLANNER_FUZZ_SEED", kDefaultSeed); }

}  // namespace

TEST(LoaderFuzz, WorldLoaderLoadsOrRejectsOnOneLine) {
  const TextMutator mutator(Syntax::kYaml, corpus(kSourceDir + "/worlds", ".yaml"));
  const QuietUrdfParser quiet;
  FuzzTally tally;
  runFuzz("world", mutator, inputCount(), seed(), tally, checkWorld);
  EXPECT_EQ(tally.failures, 0u);
  // The mutations must reach past the parser and sometimes leave a loadable world, or the test
  // would exercise little of the loader.
  EXPECT_GT(tally.loaded, tally.inputs / 50);
  EXPECT_GT(tally.rejected - tally.rejected_by_parser, tally.inputs / 5);
}

TEST(LoaderFuzz, UrdfLoaderLoadsOrRejectsOnOneLine) {
  const TextMutator mutator(Syntax::kXml, corpus(kSourceDir + "/urdf", ".urdf"));
  const QuietUrdfParser quiet;
  FuzzTally tally;
  runFuzz("urdf", mutator, inputCount(), seed(), tally, checkUrdf);
  EXPECT_EQ(tally.failures, 0u);
  EXPECT_GT(tally.loaded, tally.inputs / 20);
  EXPECT_GT(tally.rejected - tally.rejected_by_parser, tally.inputs / 50);
}

// A failure report names a seed and an input index: the same seed must make the same inputs.
TEST(LoaderFuzz, MutatorIsReproducibleFromItsSeed) {
  const TextMutator mutator(Syntax::kYaml, corpus(kSourceDir + "/worlds", ".yaml"));
  std::mt19937_64 first(7), second(7), other(8);
  size_t differ_from_other = 0;
  for (int i = 0; i < 200; ++i) {
    const MutatedInput a = mutator.next(first);
    const MutatedInput b = mutator.next(second);
    ASSERT_EQ(a.text, b.text) << i;
    ASSERT_EQ(a.recipe, b.recipe) << i;
    differ_from_other += mutator.next(other).text != a.text;
  }
  EXPECT_GT(differ_from_other, 150u);
}

TEST(LoaderFuzz, MapFileLoaderLoadsOrRejectsOnOneLine) {
  const MapCorpus maps;
  const TextMutator mutator(Syntax::kYaml, maps.yamls());
  FuzzTally tally;
  const std::string yaml_file = maps.dir() + "/fuzz.yaml";
  runFuzz("map_yaml", mutator, inputCount(), seed(), tally,
          [&](const std::string& text, FuzzTally& t) { return checkMap(text, yaml_file, t); });
  EXPECT_EQ(tally.failures, 0u);
  EXPECT_GT(tally.loaded, tally.inputs / 50);
  EXPECT_GT(tally.rejected - tally.rejected_by_parser, tally.inputs / 5);
}

TEST(LoaderFuzz, MapImagesLoadOrAreRejectedOnOneLine) {
  const MapCorpus maps;
  // Byte and line edits of the image; the YAML names the mutated copy.
  const TextMutator mutator(Syntax::kYaml, {{"map.pgm", readFile(maps.dir() + "/map.pgm")}});
  const std::string image = maps.dir() + "/fuzz.pgm";
  const std::string yaml_file = maps.dir() + "/fuzz.yaml";
  std::string yaml = maps.yamls().front().text;
  yaml.replace(yaml.find("map.pgm"), 7, "fuzz.pgm");
  FuzzTally tally;
  runFuzz("map_image", mutator, inputCount() / 5, seed(), tally,
          [&](const std::string& bytes, FuzzTally& t) {
            std::ofstream(image, std::ios::binary | std::ios::trunc) << bytes;
            return checkMap(yaml, yaml_file, t);
          });
  EXPECT_EQ(tally.failures, 0u);
  EXPECT_GT(tally.loaded, tally.inputs / 50);
  EXPECT_GT(tally.rejected, tally.inputs / 50);
}
