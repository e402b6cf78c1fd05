// experiment sim-bench: the simulation core in-process, laser on, the robot driving a fixed
// pattern; reports how much faster than real time it runs.
#include <chrono>
#include <cmath>
#include <iostream>

#include "arguments.h"
#include "commands.h"
#include "json_writer.h"
#include "rrt_replanner/sim/simulation.h"
#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner::experiment {

int runSimBench(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"world", "seconds", "physics-hz", "laser-hz", "seed"});
  const World world = loadWorld(arguments.text("world"));
  SimParams params;
  params.physics_rate = arguments.number("physics-hz", params.physics_rate);
  params.laser.rate = arguments.number("laser-hz", params.laser.rate);
  const double seconds = arguments.number("seconds", 60.0);
  if (!(seconds > 0.0)) throw UsageError("--seconds must be positive");
  params.seed = static_cast<unsigned long>(arguments.number("seed", 0.0));
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(world, params);
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }

  // A fixed pattern: a gentle slalom at 0.5 m/s, commands at 20 Hz, a scan at the laser rate.
  const double control_period = 0.05, scan_period = 1.0 / params.laser.rate;
  double next_control = 0.0, next_scan = 0.0;
  long scans = 0;
  const auto begin = std::chrono::steady_clock::now();
  while (sim->time() < seconds && sim->healthy()) {
    if (sim->time() >= next_control) {
      sim->command(0.5, 0.6 * std::sin(0.4 * sim->time()));
      next_control += control_period;
    }
    if (sim->time() >= next_scan) {
      sim->scan();
      ++scans;
      next_scan += scan_period;
    }
    sim->step();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::cout << JsonObject()
                   .add("sim_seconds", sim->time())
                   .add("wall_seconds", wall)
                   .add("real_time_factor", sim->time() / wall)
                   .add("physics_hz", params.physics_rate)
                   .add("scans", scans)
                   .add("collisions", static_cast<long>(sim->takeCollisionEvents().size()))
                   .add("healthy", sim->healthy())
                   .str()
            << std::endl;
  return sim->healthy() ? 0 : 1;
}

}  // namespace rrt_replanner::experiment
