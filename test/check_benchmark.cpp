// Benchmark of the swept checks (measures; the tests assert). Random 1 m edges (uniform start in
// the arena, uniform start yaw and direction, timed at 0.5 m/s and 1 rad/s, t0 uniform in
// [0, 60) s) on a world with its moving obstacles, on one core:
//   - checks per second with each narrowphase, over several runs: median, min, max;
//   - the false-alarm rate on free edges at margin 0: edges the checker calls colliding that the
//     dense-sampling oracle (1 mm) finds free, over the edges the oracle finds free;
//   - misses: edges the oracle finds colliding that the checker calls free (must be 0).
// With --map-cells N the world is a map instead: N x N cells of 5 cm with random axis-aligned
// blocks (0.2 to 2 m a side, some overlapping), merged into rectangles as a map's occupied cells
// are (world/occupancy_grid.h), the report's robot, no moving obstacles; the lines then also give
// the cells and the rectangles.
// usage: check_benchmark [WORLD] [--edges N] [--runs R] [--seed S] [--oracle-edges M]
//                        [--map-cells N] [--map-blocks B]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "oracle.h"
#include "rrt_replanner/collision/world_checker.h"
#include "rrt_replanner/world/occupancy_grid.h"
#include "rrt_replanner/world/package_share.h"
#include "rrt_replanner/world/world_loader.h"

using namespace rrt_replanner;

namespace {

struct Edge {
  Pose2 from, to;
  double t0;
};

std::vector<Edge> randomEdges(const World& world, const size_t count, std::mt19937_64& rng) {
  const Box2 interior = world.arena.interior();
  std::uniform_real_distribution<double> x(interior.min_x, interior.max_x);
  std::uniform_real_distribution<double> y(interior.min_y, interior.max_y);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> time(0.0, 60.0);
  std::vector<Edge> edges;
  for (size_t i = 0; i < count; ++i) {
    const Pose2 from{x(rng), y(rng), angle(rng)};
    const double direction = angle(rng);
    const Pose2 to{from.x + std::cos(direction), from.y + std::sin(direction), direction};
    edges.push_back(Edge{from, to, time(rng)});
  }
  return edges;
}

double checksPerSecond(const MotionChecker& checker, const std::vector<Edge>& edges,
                       size_t& colliding) {
  colliding = 0;
  const auto begin = std::chrono::steady_clock::now();
  for (const Edge& e : edges) colliding += checker.checkEdge(e.from, e.to, e.t0).collides;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return edges.size() / s;
}

// The report's robot on an N x N map of `blocks` random blocks.
World randomMapWorld(const int cells, const int blocks, std::mt19937_64& rng) {
  OccupancyGrid grid;
  grid.resolution = 0.05;
  grid.width = grid.height = cells;
  grid.origin = Pose2{-0.5 * cells * grid.resolution, -0.5 * cells * grid.resolution, 0.0};
  grid.cells.assign(static_cast<size_t>(cells) * cells, 0);
  std::uniform_int_distribution<int> corner(0, cells - 1), side(4, 40);
  for (int b = 0; b < blocks; ++b) {
    const int x0 = corner(rng), y0 = corner(rng);
    const int x1 = std::min(cells, x0 + side(rng)), y1 = std::min(cells, y0 + side(rng));
    for (int y = y0; y < y1; ++y) {
      std::fill_n(grid.cells.begin() + static_cast<long>(y) * cells + x0, x1 - x0, 100);
    }
  }
  World world = withStaticMap(loadWorld(packageShareDirectory() + "/worlds/report_static.yaml"),
                              staticMapFromGrid(grid, GridRules{}, kMapObstacleHeight));
  world.name = "random_map_" + std::to_string(cells);
  return world;
}

struct Spread {
  double median, min, max;
};

Spread spreadOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return Spread{v[v.size() / 2], v.front(), v.back()};
}

struct Options {
  std::string world_file = packageShareDirectory() + "/worlds/report.yaml";
  size_t edges_per_run{200000};
  size_t runs{7};
  size_t oracle_edges{20000};
  int map_cells{0};
  int map_blocks{3000};
  unsigned long seed{1};
};

constexpr char kUsage[] =
    "usage: check_benchmark [WORLD] [--edges N] [--runs R] [--seed S] [--oracle-edges M]\n"
    "                       [--map-cells N] [--map-blocks B]\n";

// A count the option needs, or std::invalid_argument naming the option.
unsigned long countOf(const std::string& option, const char* text) {
  if (text == nullptr) throw std::invalid_argument(option + " needs a value");
  char* end = nullptr;
  const long long value = std::strtoll(text, &end, 10);
  if (*text == '\0' || *end != '\0' || value < 0) {
    throw std::invalid_argument(option + " must be a non-negative integer, not '" + text + "'");
  }
  return static_cast<unsigned long>(value);
}

// The options, or std::invalid_argument naming the one that is wrong; nullopt after --help.
std::optional<Options> parseOptions(const int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() { return countOf(arg, i + 1 < argc ? argv[++i] : nullptr); };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return std::nullopt;
    } else if (arg == "--edges") {
      o.edges_per_run = value();
    } else if (arg == "--runs") {
      o.runs = value();
    } else if (arg == "--seed") {
      o.seed = value();
    } else if (arg == "--oracle-edges") {
      o.oracle_edges = value();
    } else if (arg == "--map-cells") {
      o.map_cells = static_cast<int>(value());
    } else if (arg == "--map-blocks") {
      o.map_blocks = static_cast<int>(value());
    } else if (arg.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option '" + arg + "' (try --help)");
    } else {
      o.world_file = arg;
    }
  }
  if (o.edges_per_run == 0 || o.runs == 0)
    throw std::invalid_argument("--edges and --runs must be positive");
  return o;
}

// Checks per second with each narrowphase, one JSON line each.
void timeNarrowphases(const World& world, const std::vector<Edge>& edges, const Options& o) {
  for (const Narrowphase narrowphase : {Narrowphase::kSeparatingAxes, Narrowphase::kFclGjk}) {
    CheckerParams params;
    params.narrowphase = narrowphase;
    const MotionChecker checker = makeWorldChecker(world, params, WorldObstacles::kWithMoving);
    // FCL's narrowphase is much slower: time it on a tenth of the edges.
    const std::vector<Edge> subset(edges.begin(), narrowphase == Narrowphase::kFclGjk
                                                      ? edges.begin() + edges.size() / 10
                                                      : edges.end());
    std::vector<double> rates;
    size_t colliding = 0;
    for (size_t r = 0; r < o.runs; ++r) {
      rates.push_back(checksPerSecond(checker, subset, colliding));
    }
    const Spread s = spreadOf(rates);
    std::printf(
        "{\"benchmark\": \"check\", \"world\": \"%s\", \"narrowphase\": \"%s\", \"edges\": %zu, "
        "\"runs\": %zu, \"seed\": %lu, \"margin\": %.2f, \"colliding_fraction\": %.4f, "
        "\"checks_per_second\": {\"median\": %.0f, \"min\": %.0f, \"max\": %.0f}}\n",
        world.name.c_str(), narrowphase == Narrowphase::kFclGjk ? "fcl" : "sat", subset.size(),
        o.runs, o.seed, params.margin, static_cast<double>(colliding) / subset.size(), s.median,
        s.min, s.max);
    std::fflush(stdout);
  }
}

// False alarms and misses at margin 0 against the oracle, one JSON line; the number of misses.
size_t compareWithOracle(const World& world, const std::vector<Edge>& edges, const Options& o) {
  CheckerParams params;
  params.margin = 0.0;
  const MotionChecker checker = makeWorldChecker(world, params, WorldObstacles::kWithMoving);
  const std::vector<oracle::Obstacle> obstacles = oracle::obstaclesOf(world, true);
  const size_t count = std::min(o.oracle_edges, edges.size());
  size_t free_edges = 0, false_alarms = 0, misses = 0;
  for (size_t i = 0; i < count; ++i) {
    const Edge& e = edges[i];
    const bool collides = checker.checkEdge(e.from, e.to, e.t0).collides;
    const oracle::Result truth =
        oracle::check(oracle::Edge{e.from, e.to, e.t0}, world.robot().footprint, 0.0, obstacles,
                      world.arena, 0.001);
    if (!truth.collides) {
      ++free_edges;
      false_alarms += collides;
    } else if (!collides) {
      ++misses;
    }
  }
  std::printf(
      "{\"benchmark\": \"false_alarms\", \"world\": \"%s\", \"edges\": %zu, \"seed\": %lu, "
      "\"margin\": 0, \"oracle_resolution_m\": 0.001, \"free_edges\": %zu, \"false_alarms\": %zu, "
      "\"false_alarm_rate\": %.5f, \"misses\": %zu}\n",
      world.name.c_str(), count, o.seed, free_edges, false_alarms,
      free_edges > 0 ? static_cast<double>(false_alarms) / free_edges : 0.0, misses);
  return misses;
}

// Exit status 0, 1 when the checker missed a contact the oracle found, 2 on bad input.
int run(const Options& o) {
  std::mt19937_64 rng(o.seed);
  const World world =
      o.map_cells > 0 ? randomMapWorld(o.map_cells, o.map_blocks, rng) : loadWorld(o.world_file);
  if (o.map_cells > 0) {
    std::printf(
        "{\"benchmark\": \"map\", \"world\": \"%s\", \"cells\": [%d, %d], "
        "\"resolution_m\": 0.05, \"blocks\": %d, \"rectangles\": %zu}\n",
        world.name.c_str(), o.map_cells, o.map_cells, o.map_blocks, world.blocks.size());
  }
  const std::vector<Edge> edges = randomEdges(world, o.edges_per_run, rng);
  timeNarrowphases(world, edges, o);
  return compareWithOracle(world, edges, o) == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::optional<Options> options = parseOptions(argc, argv);
    return options ? run(*options) : 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "check_benchmark: %s\n", error.what());
    return 2;
  }
}
