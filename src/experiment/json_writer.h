// One JSON object on one line, built field by field (the `experiment` output contract).
// Non-finite numbers are written as null: JSON has no NaN.
#pragma once

#include <sstream>
#include <string>

namespace rrt_replanner::experiment {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, bool value);
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, int value);
  JsonObject& add(const std::string& key, long value);
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value) {
    return add(key, std::string(value));
  }
  JsonObject& addNull(const std::string& key);
  // `json` must already be valid JSON (a nested object or array).
  JsonObject& addRaw(const std::string& key, const std::string& json);

  std::string str() const { return "{" + body_.str() + "}"; }

  static std::string quote(const std::string& text);
  static std::string number(double value);

 private:
  void key(const std::string& name);
  std::ostringstream body_;
  bool empty_{true};
};

}  // namespace rrt_replanner::experiment
