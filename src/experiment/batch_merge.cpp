#include "batch_merge.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "batch_json.h"
#include "episode_table.h"
#include "json_writer.h"

namespace rrt_replanner::experiment {
namespace {

struct Record {
  const RecordLine* line;
  std::string sweep;
  long unit, units, cell, robot, robots;
  JsonValue row;  // the fields that name the row
  EpisodeSample sample;
};

Record readRecord(const RecordLine& line) {
  try {
    const JsonValue json = JsonValue::parse(line.text);
    const JsonValue& row = json.at("row");
    row.members();
    return Record{&line,
                  json.at("sweep").string(),
                  json.at("unit").integer(),
                  json.at("units").integer(),
                  json.at("cell").integer(),
                  json.at("robot_index").integer(),
                  json.at("robots").integer(),
                  row,
                  EpisodeSample::fromJson(json.at("samples"))};
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(line.origin + ": not a record of table2 or sweep --records (" +
                             error.what() + ")");
  }
}

// All of one grid, each (unit, robot) once, every unit with all its robots.
void checkWhole(const std::vector<Record>& records) {
  const Record& first = records.front();
  std::map<long, std::pair<long, long>> robots_seen;  // unit -> (records, robots it had)
  for (size_t i = 0; i < records.size(); ++i) {
    const Record& r = records[i];
    if (r.sweep != first.sweep || r.units != first.units) {
      throw std::runtime_error("records of different grids: " + first.sweep + " (" +
                               first.line->origin + ") and " + r.sweep + " (" + r.line->origin +
                               ")");
    }
    if (r.unit < 0 || r.unit >= r.units || r.robot < 0 || r.robot >= r.robots) {
      throw std::runtime_error(r.line->origin + ": unit or robot out of range");
    }
    if (i > 0 && r.unit == records[i - 1].unit && r.robot == records[i - 1].robot) {
      throw std::runtime_error("unit " + std::to_string(r.unit) + " robot " +
                               std::to_string(r.robot) + " given twice (" +
                               records[i - 1].line->origin + ", " + r.line->origin + ")");
    }
    auto& seen = robots_seen[r.unit];
    ++seen.first;
    seen.second = r.robots;
  }
  long missing = 0, first_missing = -1;
  for (long unit = 0; unit < first.units; ++unit) {
    const auto seen = robots_seen.find(unit);
    if (seen != robots_seen.end() && seen->second.first == seen->second.second) continue;
    if (seen != robots_seen.end()) {
      throw std::runtime_error("unit " + std::to_string(unit) + " has records of " +
                               std::to_string(seen->second.first) + " of its " +
                               std::to_string(seen->second.second) + " robots");
    }
    if (missing++ == 0) first_missing = unit;
  }
  if (missing > 0) {
    throw std::runtime_error("incomplete grid " + first.sweep + ": " + std::to_string(missing) +
                             " of " + std::to_string(first.units) +
                             " units missing (the first: unit " + std::to_string(first_missing) +
                             "; a shard not given?)");
  }
}

// The row of one cell: the fields that name it, as the records wrote them, then the figures.
std::string row(const JsonValue& fields, const EpisodeSamples& samples) {
  JsonObject row;
  for (const auto& [name, value] : fields.members()) row.addRaw(name, value.raw());
  return addTable2Statistics(row, samples).str();
}

}  // namespace

std::vector<std::string> rowsFromRecords(const RecordLines& lines) {
  if (lines.empty()) throw std::runtime_error("no records");
  std::vector<Record> records;
  for (const RecordLine& line : lines) records.push_back(readRecord(line));
  // The order the episodes ran in one process: sums and quantiles come out the same.
  std::stable_sort(records.begin(), records.end(), [](const Record& a, const Record& b) {
    return a.unit != b.unit ? a.unit < b.unit : a.robot < b.robot;
  });
  checkWhole(records);
  std::vector<std::string> rows;
  EpisodeSamples samples;
  for (size_t i = 0; i < records.size(); ++i) {
    const Record& r = records[i];
    if (i > 0 && records[i - 1].cell == r.cell && records[i - 1].row.raw() != r.row.raw()) {
      throw std::runtime_error(r.line->origin + ": cell " + std::to_string(r.cell) +
                               " named differently in another record");
    }
    samples.add(r.sample);
    if (i + 1 == records.size() || records[i + 1].cell != r.cell) {
      rows.push_back(row(r.row, samples));
      samples = EpisodeSamples{};
    }
  }
  return rows;
}

}  // namespace rrt_replanner::experiment
