// The options that set up an episode's robot and world (margin, horizon, latency, the tracker's
// and the follower's knobs, the safety pieces' flags): `experiment episode`, table2 and sweep
// read the same ones the same way.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "arguments.h"
#include "episode_runner.h"

namespace rrt_replanner::experiment {

// The flags every episode verb takes.
extern const std::set<std::string> kEpisodeFlags;

// `options` and the episode options every episode verb takes.
std::set<std::string> withEpisodeOptions(std::set<std::string> options);

// The episode options and flags of `args` (a verb's arguments), in their order: what each cell
// of a grid of episodes shares.
std::vector<std::string> episodeArguments(const std::vector<std::string>& args);

// The episode options of `arguments` into `settings`; throws UsageError for bad values.
void readEpisodeOptions(const Arguments& arguments, EpisodeSettings& settings);

}  // namespace rrt_replanner::experiment
