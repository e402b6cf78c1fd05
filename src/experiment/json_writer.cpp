#include "json_writer.h"

#include <cmath>
#include <cstdio>

namespace rrt_replanner::experiment {

void JsonObject::key(const std::string& name) {
  if (!empty_) body_ << ", ";
  empty_ = false;
  body_ << quote(name) << ": ";
}

JsonObject& JsonObject::add(const std::string& name, const bool value) {
  key(name);
  body_ << (value ? "true" : "false");
  return *this;
}

JsonObject& JsonObject::add(const std::string& name, const double value) {
  key(name);
  body_ << number(value);
  return *this;
}

JsonObject& JsonObject::add(const std::string& name, const int value) {
  key(name);
  body_ << value;
  return *this;
}

JsonObject& JsonObject::add(const std::string& name, const long value) {
  key(name);
  body_ << value;
  return *this;
}

JsonObject& JsonObject::add(const std::string& name, const std::string& value) {
  key(name);
  body_ << quote(value);
  return *this;
}

JsonObject& JsonObject::addNull(const std::string& name) {
  key(name);
  body_ << "null";
  return *this;
}

JsonObject& JsonObject::addRaw(const std::string& name, const std::string& json) {
  key(name);
  body_ << json;
  return *this;
}

std::string JsonObject::quote(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string JsonObject::number(const double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", value);
  return buffer;
}

}  // namespace rrt_replanner::experiment
