// experiment check: swept checks of single edges or a batch of cases on a world.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <iostream>

#include "arguments.h"
#include "commands.h"
#include "json_writer.h"
#include "rrt_replanner/collision/world_checker.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner::experiment {
namespace {

struct Case {
  Pose2 from;
  Pose2 to;
  double t0{0.0};
  bool has_t1{false};
  double t1{0.0};
};

double caseNumber(const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) throw UsageError(what + ": expected a number");
  return parseNumber(node.Scalar(), what);
}

Pose2 casePose(const YAML::Node& node, const std::string& what) {
  if (!node || !node.IsSequence() || node.size() != 3) {
    throw UsageError(what + ": expected [x, y, yaw]");
  }
  return Pose2{caseNumber(node[0], what + "[0]"), caseNumber(node[1], what + "[1]"),
               caseNumber(node[2], what + "[2]")};
}

// The cases file is JSON, which yaml-cpp reads as YAML flow style.
std::vector<Case> readCases(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw UsageError(file + ": cannot open");
  } catch (const YAML::Exception& error) {
    throw UsageError(file + ":" + std::to_string(error.mark.line + 1) + ": " + error.msg);
  }
  if (!root.IsMap() || !root["cases"] || !root["cases"].IsSequence()) {
    throw UsageError(file + ": expected {\"cases\": [...]}");
  }
  std::vector<Case> cases;
  const YAML::Node list = root["cases"];
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string what = file + ": cases[" + std::to_string(i) + "]";
    const YAML::Node item = list[i];
    if (!item.IsMap()) throw UsageError(what + ": expected an object");
    for (const auto& entry : item) {
      const std::string key = entry.first.Scalar();
      if (key != "from" && key != "to" && key != "t0" && key != "t1") {
        throw UsageError(what + ": unknown key '" + key + "'");
      }
    }
    Case c;
    c.from = casePose(item["from"], what + ".from");
    c.to = casePose(item["to"], what + ".to");
    if (item["t0"]) c.t0 = caseNumber(item["t0"], what + ".t0");
    if (item["t1"]) {
      c.has_t1 = true;
      c.t1 = caseNumber(item["t1"], what + ".t1");
      if (c.t1 < c.t0) throw UsageError(what + ": t1 is before t0");
    }
    cases.push_back(c);
  }
  return cases;
}

std::string resultJson(const CheckResult& result) {
  JsonObject json;
  json.add("collides", result.collides);
  if (result.collides) {
    json.add("time_of_contact", result.time_of_contact).add("obstacle", result.obstacle);
  } else {
    json.addNull("time_of_contact").addNull("obstacle");
  }
  return json.str();
}

CheckResult check(const MotionChecker& checker, const Case& c) {
  return c.has_t1 ? checker.checkEdge(c.from, c.to, c.t0, c.t1)
                  : checker.checkEdge(c.from, c.to, c.t0);
}

// --margin and --narrowphase.
CheckerParams checkerParams(const Arguments& arguments) {
  CheckerParams params;
  params.margin = arguments.number("margin", params.margin);
  if (params.margin < 0.0) throw UsageError("--margin must be >= 0");
  if (arguments.has("narrowphase")) {
    const std::string name = arguments.text("narrowphase");
    if (name == "sat") {
      params.narrowphase = Narrowphase::kSeparatingAxes;
    } else if (name == "fcl") {
      params.narrowphase = Narrowphase::kFclGjk;
    } else {
      throw UsageError("--narrowphase expects 'sat' or 'fcl', got '" + name + "'");
    }
  }
  return params;
}

// --footprint L,W, or the robot's.
Footprint robotFootprint(const Arguments& arguments, const World& world) {
  if (!arguments.has("footprint")) return world.robot().footprint;
  const std::vector<double> size = arguments.numbers("footprint", 2);
  if (!(size[0] > 0.0 && size[1] > 0.0)) throw UsageError("--footprint sizes must be positive");
  return Footprint::centered(size[0], size[1]);
}

// --cases: one line per case, then the count and the rate.
void checkCases(const MotionChecker& checker, const Arguments& arguments) {
  for (const char* single : {"from", "to", "t0", "t1"}) {
    if (arguments.has(single)) {
      throw UsageError(std::string("--") + single + " cannot be combined with --cases");
    }
  }
  const std::vector<Case> cases = readCases(arguments.text("cases"));
  std::vector<CheckResult> results;
  results.reserve(cases.size());
  const auto begin = std::chrono::steady_clock::now();
  for (const Case& c : cases) results.push_back(check(checker, c));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  long colliding = 0;
  for (const CheckResult& result : results) {
    std::cout << resultJson(result) << "\n";
    colliding += result.collides ? 1 : 0;
  }
  std::cout << JsonObject()
                   .add("cases", static_cast<long>(cases.size()))
                   .add("colliding", colliding)
                   .add("checks_per_second", seconds > 0.0 ? cases.size() / seconds : 0.0)
                   .str()
            << std::endl;
}

// --from, --to, --t0, --t1.
Case singleCase(const Arguments& arguments) {
  Case c;
  c.from = arguments.pose("from");
  c.to = arguments.pose("to");
  c.t0 = arguments.number("t0", 0.0);
  if (arguments.has("t1")) {
    c.has_t1 = true;
    c.t1 = arguments.number("t1");
    if (c.t1 < c.t0) throw UsageError("--t1 is before --t0");
  }
  return c;
}

}  // namespace

int runCheck(const std::vector<std::string>& args) {
  const Arguments arguments(
      args, {"world", "from", "to", "t0", "t1", "cases", "footprint", "margin", "narrowphase"});
  const World world = loadWorld(arguments.text("world"));
  const CheckerParams params = checkerParams(arguments);
  const Footprint footprint = robotFootprint(arguments, world);
  const MotionChecker checker =
      makeWorldChecker(world, params, WorldObstacles::kWithMoving, &footprint);
  if (arguments.has("cases")) {
    checkCases(checker, arguments);
  } else {
    std::cout << resultJson(check(checker, singleCase(arguments))) << std::endl;
  }
  return 0;
}

}  // namespace rrt_replanner::experiment
