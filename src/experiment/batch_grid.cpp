#include "batch_grid.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "batch_merge.h"
#include "batch_pool.h"
#include "episode_options.h"
#include "episode_table.h"
#include "json_writer.h"
#include "rrt_replanner/world/world_loader.h"
#include "sweep.h"

namespace rrt_replanner::experiment {
namespace {

// FNV-1a, 64 bits: the same text gives the same id on every machine a shard runs on.
void hashInto(std::uint64_t& hash, const std::string& text) {
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  hash ^= 0xff;  // a separator, so that ("ab", "c") and ("a", "bc") differ
  hash *= 1099511628211ULL;
}

std::string fileText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// A whole number of at least `least`, else nothing.
bool wholeAtLeast(const std::string& text, const long least, long& value) {
  size_t used = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && value >= least;
}

// Every choice of one value per axis, the last axis varying fastest (like the digits of a number).
std::vector<std::vector<std::string>> combinations(const std::vector<GridAxis>& axes) {
  std::vector<std::vector<std::string>> all{{}};
  for (const GridAxis& axis : axes) {
    std::vector<std::vector<std::string>> longer;
    for (const std::vector<std::string>& first : all) {
      for (const std::string& value : axis.values) {
        longer.push_back(first);
        longer.back().push_back(value);
      }
    }
    all = std::move(longer);
  }
  return all;
}

}  // namespace

EpisodeGrid::EpisodeGrid(GridSpec spec) : spec_(std::move(spec)) {
  for (const std::string& file : spec_.world_files) worlds_.push_back(loadWorld(file));
  // Cells in the order of the rows: world, algorithm, then the values of the axes.
  for (size_t w = 0; w < worlds_.size(); ++w) {
    for (const std::string& algorithm : spec_.algorithms) {
      for (std::vector<std::string>& values : combinations(spec_.axes)) {
        Cell cell{w, algorithm, std::move(values), ""};
        settings(cell, 0);  // bad values are a usage error before anything runs
        cell.row = rowFields(cell);
        cells_.push_back(std::move(cell));
      }
    }
  }
  id_ = fingerprint();
}

EpisodeSettings EpisodeGrid::settings(const Cell& cell, const long seed) const {
  std::vector<std::string> args = spec_.episode_arguments;
  for (size_t a = 0; a < spec_.axes.size(); ++a) {
    args.push_back("--" + spec_.axes[a].option);
    args.push_back(cell.values[a]);
  }
  const Arguments arguments(args, withEpisodeOptions({"iterations"}), kEpisodeFlags);
  EpisodeSettings settings;
  readEpisodeOptions(arguments, settings);
  setAlgorithm(settings, cell.algorithm);
  settings.supervisor.iterations =
      positiveCount(arguments.number("iterations", 1000), "iterations");
  settings.seed = static_cast<unsigned long>(seed);
  settings.log_collisions = false;
  return settings;
}

std::string EpisodeGrid::rowFields(const Cell& cell) const {
  JsonObject row;
  if (spec_.verb == "table2") row.add("table", 2);
  row.add("world", worlds_[cell.world].name).add("algorithm", cell.algorithm);
  for (size_t a = 0; a < spec_.axes.size(); ++a) {
    std::string key = spec_.axes[a].option;
    for (char& c : key) c = c == '-' ? '_' : c;
    const std::string& value = cell.values[a];
    // Numbers as numbers (the iteration budget of table2's rows), words (latency) as strings.
    try {
      row.add(key, parseNumber(value, key));
    } catch (const UsageError&) {
      row.add(key, value);
    }
  }
  return row.add("seeds", spec_.seeds).str();
}

std::string EpisodeGrid::fingerprint() const {
  std::uint64_t hash = 14695981039346656037ULL;
  hashInto(hash, spec_.verb);
  hashInto(hash, std::to_string(spec_.seeds));
  for (const std::string& file : spec_.world_files) hashInto(hash, fileText(file));
  for (const std::string& algorithm : spec_.algorithms) hashInto(hash, algorithm);
  for (const GridAxis& axis : spec_.axes) {
    hashInto(hash, axis.option);
    for (const std::string& value : axis.values) hashInto(hash, value);
  }
  for (const std::string& arg : spec_.episode_arguments) hashInto(hash, arg);
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string EpisodeGrid::describe(const size_t unit) const {
  const Cell& cell = cells_[unit / static_cast<size_t>(spec_.seeds)];
  std::string text =
      "unit " + std::to_string(unit) + " (" + worlds_[cell.world].name + " " + cell.algorithm;
  for (size_t a = 0; a < spec_.axes.size(); ++a) {
    text += " " + spec_.axes[a].option + "=" + cell.values[a];
  }
  return text + " seed " + std::to_string(unit % static_cast<size_t>(spec_.seeds)) + ")";
}

std::string EpisodeGrid::records(const size_t unit) const {
  const size_t c = unit / static_cast<size_t>(spec_.seeds);
  const Cell& cell = cells_[c];
  const World& world = worlds_[cell.world];
  const EpisodeSettings s = settings(cell, static_cast<long>(unit % spec_.seeds));
  const std::vector<EpisodeResult> results = runEpisodeOnce(world, s);
  std::string lines;
  for (size_t r = 0; r < results.size(); ++r) {
    JsonObject line;
    line.add("sweep", id_)
        .add("unit", static_cast<long>(unit))
        .add("units", static_cast<long>(units()))
        .add("cell", static_cast<long>(c))
        .add("robot_index", static_cast<long>(r))
        .add("robots", static_cast<long>(results.size()))
        .addRaw("row", cell.row);
    episodeLine(line, world, results, r, s);
    lines += line.addRaw("samples", EpisodeSample::of(results[r]).exactJson()).str() + "\n";
  }
  return lines;
}

std::set<std::string> batchVerbOptions(std::set<std::string> own) {
  own.insert({"jobs", "shard"});
  return withEpisodeOptions(own);
}

std::set<std::string> batchVerbFlags() {
  std::set<std::string> flags = kEpisodeFlags;
  flags.insert("records");
  return flags;
}

BatchOptions BatchOptions::read(const Arguments& arguments) {
  BatchOptions options;
  if (arguments.has("jobs") && !wholeAtLeast(arguments.text("jobs"), 1, options.jobs)) {
    throw UsageError("--jobs expects a whole number of processes, at least 1, got '" +
                     arguments.text("jobs") + "'");
  }
  if (arguments.has("shard")) {
    const std::string text = arguments.text("shard");
    const size_t slash = text.find('/');
    if (slash == std::string::npos || !wholeAtLeast(text.substr(0, slash), 0, options.shard) ||
        !wholeAtLeast(text.substr(slash + 1), 1, options.shards) ||
        options.shard >= options.shards) {
      throw UsageError("--shard expects K/N with 0 <= K < N (K from 0), got '" + text + "'");
    }
  }
  options.records = arguments.flag("records") || arguments.has("shard");
  return options;
}

int runGrid(const EpisodeGrid& grid, const BatchOptions& options) {
  std::vector<size_t> units;
  for (size_t unit = 0; unit < grid.units(); ++unit) {
    if (static_cast<long>(unit % static_cast<size_t>(options.shards)) == options.shard) {
      units.push_back(unit);
    }
  }
  const BatchWork work{[&grid](const size_t unit) { return grid.records(unit); },
                       [&grid](const size_t unit) { return grid.describe(unit); }, grid.verb()};
  const std::vector<std::string> outputs = runUnits(units, options.jobs, work);
  if (options.records) {
    for (const std::string& output : outputs) std::cout << output;
    std::cout.flush();
    return 0;
  }
  RecordLines lines;
  for (size_t i = 0; i < outputs.size(); ++i) {
    std::istringstream stream(outputs[i]);
    std::string text;
    while (std::getline(stream, text)) lines.push_back({grid.describe(units[i]), text});
  }
  for (const std::string& row : rowsFromRecords(lines)) std::cout << row << std::endl;
  return 0;
}

}  // namespace rrt_replanner::experiment
