#include "batch_json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace rrt_replanner::experiment {

// Recursive descent over the text; each value remembers the span it was read from.
class JsonParser {
 public:
  explicit JsonParser(const std::string& text) : text_(text) {}

  JsonValue value() {
    skipSpaces();
    const size_t begin = at_;
    JsonValue v;
    const char c = peek();
    if (c == '{') {
      readObject(v);
    } else if (c == '[') {
      readArray(v);
    } else if (c == '"') {
      v.kind_ = JsonValue::Kind::kString;
      v.string_ = readString();
    } else if (literal("true") || literal("false")) {
      v.kind_ = JsonValue::Kind::kBool;
      v.boolean_ = text_[begin] == 't';
    } else if (literal("null")) {
      v.kind_ = JsonValue::Kind::kNull;
    } else {
      readNumber(v);
    }
    v.raw_ = text_.substr(begin, at_ - begin);
    skipSpaces();
    return v;
  }

  bool atEnd() const { return at_ == text_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("bad JSON at character " + std::to_string(at_ + 1) + ": " + what);
  }

 private:
  char peek() const { return at_ < text_.size() ? text_[at_] : '\0'; }
  void skipSpaces() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\r'))
      ++at_;
  }
  void take(const char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++at_;
  }
  bool literal(const std::string& word) {
    if (text_.compare(at_, word.size(), word) != 0) return false;
    at_ += word.size();
    return true;
  }

  void readObject(JsonValue& v) {
    v.kind_ = JsonValue::Kind::kObject;
    readList('{', '}', [this, &v] {
      skipSpaces();
      std::string key = readString();
      skipSpaces();
      take(':');
      v.members_.emplace_back(std::move(key), value());
    });
  }

  void readArray(JsonValue& v) {
    v.kind_ = JsonValue::Kind::kArray;
    readList('[', ']', [this, &v] { v.items_.push_back(value()); });
  }

  // open, items separated by commas (each read by readItem), close.
  template <typename ReadItem>
  void readList(const char open, const char close, const ReadItem& readItem) {
    take(open);
    skipSpaces();
    if (peek() == close) return take(close);
    do {
      readItem();
    } while (peek() == ',' && (++at_, true));
    take(close);
  }

  // The writer escapes only quotes, backslashes and control characters (json_writer.cpp).
  std::string readString() {
    take('"');
    std::string out;
    while (peek() != '"') {
      if (atEnd()) fail("unterminated string");
      char c = text_[at_++];
      if (c == '\\') {
        const char e = peek();
        ++at_;
        if (e == 'n') {
          c = '\n';
        } else if (e == 't') {
          c = '\t';
        } else if (e == 'u') {
          c = static_cast<char>(std::strtol(text_.substr(at_, 4).c_str(), nullptr, 16));
          at_ += 4;
        } else {
          c = e;
        }
      }
      out += c;
    }
    take('"');
    return out;
  }

  void readNumber(JsonValue& v) {
    const char* begin = text_.c_str() + at_;
    char* end = nullptr;
    v.number_ = std::strtod(begin, &end);
    if (end == begin) fail("expected a value");
    at_ += static_cast<size_t>(end - begin);
    v.kind_ = JsonValue::Kind::kNumber;
  }

  const std::string& text_;
  size_t at_{0};
};

JsonValue JsonValue::parse(const std::string& text) {
  JsonParser parser(text);
  JsonValue v = parser.value();
  if (!parser.atEnd()) parser.fail("text after the value");
  return v;
}

void JsonValue::expect(const Kind kind, const char* what) const {
  if (kind_ != kind) throw std::runtime_error(std::string("expected ") + what + ", got " + raw_);
}

bool JsonValue::boolean() const {
  expect(Kind::kBool, "true or false");
  return boolean_;
}

double JsonValue::number() const {
  expect(Kind::kNumber, "a number");
  return number_;
}

long JsonValue::integer() const {
  if (number() != std::floor(number_)) throw std::runtime_error("expected a whole number: " + raw_);
  return static_cast<long>(number_);
}

const std::string& JsonValue::string() const {
  expect(Kind::kString, "a string");
  return string_;
}

const std::vector<JsonValue>& JsonValue::items() const {
  expect(Kind::kArray, "an array");
  return items_;
}

const std::vector<std::pair<std::string, JsonValue>>& JsonValue::members() const {
  expect(Kind::kObject, "an object");
  return members_;
}

double JsonValue::exactNumber() const {
  if (kind_ != Kind::kString) return number();
  if (string_ == "nan") return std::nan("");
  if (string_ == "inf") return INFINITY;
  if (string_ == "-inf") return -INFINITY;
  throw std::runtime_error("expected a number, got " + raw_);
}

std::string exactNumber(const double value) {
  if (std::isnan(value)) return "\"nan\"";
  if (std::isinf(value)) return value > 0 ? "\"inf\"" : "\"-inf\"";
  char buffer[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

const JsonValue& JsonValue::at(const std::string& key) const {
  for (const auto& [name, value] : members()) {
    if (name == key) return value;
  }
  throw std::runtime_error("no field \"" + key + "\"");
}

}  // namespace rrt_replanner::experiment
