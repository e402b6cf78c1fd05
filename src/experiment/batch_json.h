// Reading back the JSON lines `experiment` writes (json_writer.h): the records of a batch that
// `experiment merge` sums up. A small reader for that output, not a general JSON library: it
// keeps each value's text as written, so that a row copied from a record comes out byte for byte.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rrt_replanner::experiment {

class JsonValue {
 public:
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };

  // One value filling all of `text` (spaces around it allowed); throws std::runtime_error.
  static JsonValue parse(const std::string& text);

  Kind kind() const { return kind_; }
  const std::string& raw() const { return raw_; }  // the value's text as written
  bool boolean() const;
  double number() const;
  long integer() const;        // a number that is whole
  double exactNumber() const;  // what exactNumber(double) wrote
  const std::string& string() const;
  const std::vector<JsonValue>& items() const;  // of an array
  // The member `key` of an object; throws if there is none.
  const JsonValue& at(const std::string& key) const;
  const std::vector<std::pair<std::string, JsonValue>>& members() const;

 private:
  friend class JsonParser;
  void expect(Kind kind, const char* what) const;

  Kind kind_{Kind::kNull};
  std::string raw_;
  bool boolean_{false};
  double number_{0.0};
  std::string string_;
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

// A double as JSON text that reads back as the same double: the fewest significant digits that
// do (17 always do), and the strings "nan", "inf", "-inf" for what JSON has no number for.
// JsonObject's ten digits are for people; records that rows are summed from need these.
std::string exactNumber(double value);

}  // namespace rrt_replanner::experiment
