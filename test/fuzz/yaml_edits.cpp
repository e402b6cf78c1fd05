// Edits that know YAML well enough to keep most inputs parsable: numbers replaced by NaN, infinity,
// -1, 1e308, 0, ...; keys dropped, duplicated or renamed; values of the wrong type; deep nesting;
// anchors and aliases; odd strings, tags and document markers.
#include <algorithm>
#include <functional>

#include "fuzz/text_edits.h"

namespace rrt_replanner {
namespace testing {
namespace {

bool isKeyStart(const char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isKeyChar(const char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

size_t lineBegin(const std::string& text, const size_t at) {
  const size_t newline = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
  return newline == std::string::npos ? 0 : newline + 1;
}

size_t lineEnd(const std::string& text, const size_t at) {
  const size_t newline = text.find('\n', at);
  return newline == std::string::npos ? text.size() : newline + 1;
}

size_t indentOf(const std::string& text, const Span line) {
  size_t i = line.begin;
  while (i < line.end && text[i] == ' ') ++i;
  return i - line.begin;
}

// A `key: value` entry. A block entry starts its line (after indentation or "- "); its `lines`
// run from its line's start to the end of its value's last line.
struct Entry {
  Span key;
  Span value;
  bool block{false};
  Span lines;
};

// The end of a flow value starting at `begin`: the first ',', '}' or ']' outside brackets, a
// newline outside brackets, or a comment.
size_t flowValueEnd(const std::string& text, size_t begin) {
  int depth = 0;
  for (size_t i = begin; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '[' || c == '{') ++depth;
    if (depth == 0 && (c == ',' || c == '}' || c == ']' || c == '\n')) return i;
    if (depth == 0 && c == '#' && i > begin && text[i - 1] == ' ') return i - 1;
    if (c == ']' || c == '}') --depth;
  }
  return text.size();
}

Entry entryAt(const std::string& text, const Span key) {
  Entry entry;
  entry.key = key;
  const Span line{lineBegin(text, key.begin), lineEnd(text, key.begin)};
  const std::string before = text.substr(line.begin, key.begin - line.begin);
  entry.block = before.find_first_not_of(" -") == std::string::npos;
  size_t value_begin = key.end + 1;  // after ':'
  while (value_begin < text.size() && text[value_begin] == ' ') ++value_begin;
  const bool value_on_next_lines =
      value_begin >= text.size() || text[value_begin] == '\n' || text[value_begin] == '#';
  if (!value_on_next_lines) {
    entry.value = Span{value_begin, flowValueEnd(text, value_begin)};
    entry.lines = Span{line.begin, lineEnd(text, entry.value.end)};
    return entry;
  }
  // A block value: the following lines indented deeper than the key, or list items at its column.
  const size_t column = key.begin - line.begin;
  size_t end = line.end;
  while (end < text.size()) {
    const Span next{end, lineEnd(text, end)};
    const size_t indent = indentOf(text, next);
    const bool blank = next.begin + indent >= next.end || text[next.begin + indent] == '\n';
    const bool item = indent == column && text.compare(next.begin + indent, 2, "- ") == 0;
    if (!(blank || indent > column || item)) break;
    end = next.end;
  }
  entry.value = Span{line.end, end};
  entry.lines = Span{line.begin, end};
  return entry;
}

std::vector<Entry> entries(const std::string& text) {
  std::vector<Entry> found;
  for (size_t i = 0; i < text.size(); ++i) {
    static const std::string kSeparators = " \t{,\n";
    const bool after_separator = i == 0 || kSeparators.find(text[i - 1]) != std::string::npos;
    if (!isKeyStart(text[i]) || !after_separator) continue;
    size_t end = i;
    while (end < text.size() && isKeyChar(text[end])) ++end;
    const bool colon = end < text.size() && text[end] == ':' &&
                       (end + 1 == text.size() || text[end + 1] == ' ' || text[end + 1] == '\n');
    const size_t line = lineBegin(text, i);
    const auto key_begin = text.begin() + i;
    const bool in_comment = std::find(text.begin() + line, key_begin, '#') != key_begin;
    if (colon && !in_comment) found.push_back(entryAt(text, Span{i, end}));
    i = end;
  }
  return found;
}

// Replaces an entry's value with an inline one; a block value's lines become one line.
void replaceValue(std::string& text, const Entry& entry, const std::string& value) {
  const bool block_value = entry.value.begin > entry.key.end + 2;
  text.replace(entry.value.begin, entry.value.size(), block_value ? " " + value + "\n" : value);
}

const std::vector<std::string> kBadNumbers{
    ".nan",  ".NaN", "nan",   ".inf",   "-.inf", "inf",    "-1",       "-0",
    "0",     "0.0",  "1e308", "-1e308", "1e309", "1e-320", "4.9e-324", "99999999999999999999999",
    "0x1F",  "0o17", "1_000", "+1",     "1e",    "1.2.3",  "--1",      "~",
    "null",  "''",   "[]",    "{}",     "true",  "abc",    "\"1\"",    "1e30",
    "-1e30", "1e15"};

const std::vector<std::string> kKeys{
    "format",      "name",      "arena",  "size",        "wall_thickness",
    "wall_height", "robot",     "urdf",   "start",       "goal",
    "blocks",      "center",    "height", "yaw",         "moving_obstacles",
    "path",        "mode",      "speed",  "drive",       "colour",
    "robots",      "namespace", "Name",   "\"name\"",    "'size'",
    "<<",          "1",         "~",      "\"na\\nme\"", "\"a\\rb\"",
    "? size",      "[a, b]",    "{k: v}"};

const std::vector<std::string> kWrongValues{"[1, 2]",
                                            "[]",
                                            "{}",
                                            "{a: 1}",
                                            "hello",
                                            "''",
                                            "~",
                                            "null",
                                            "[[1, 2], [3, 4]]",
                                            "true",
                                            "1",
                                            "-1",
                                            "[1, 2, 3]",
                                            "[.nan, 1]",
                                            "[1e308, 1e308]",
                                            "[1e308, -1e308, 0]",
                                            "[husky.urdf]",
                                            "{size: [1, 2]}",
                                            "!!binary aGVsbG8=",
                                            "*nope",
                                            "\"a\\nb\"",
                                            "\"\\u0000\"",
                                            "[[0, 0], [0, 0]]",
                                            "[[1e308, 0], [-1e308, 0]]",
                                            "[[0, 0], [1e-300, 0]]",
                                            "[[0, 0], [5e-324, 0]]",
                                            "[1, [2]]"};

const std::vector<std::string> kOddStrings{"\"two\\nlines\"",
                                           "|\n  two\n  lines\n",
                                           ">\n  folded\n  text\n",
                                           "\"tab\\there\"",
                                           "\"nul\\0byte\"",
                                           "\"\"",
                                           "/",
                                           ".",
                                           "..",
                                           "/dev/null",
                                           "../urdf/husky.urdf",
                                           "'husky.urdf '",
                                           "\"\\xff\"",
                                           "wall_north",
                                           "block_1",
                                           "husky_obs_1",
                                           "loop",
                                           "wheels",
                                           "patrol",
                                           "kinematic",
                                           "\"\\u00e9\"",
                                           "husky.urdf",
                                           "/nonexistent/husky.urdf",
                                           "\"\\r\"",
                                           "'multi\n  line'"};

const std::vector<std::string> kTags{
    "!!str ", "!!int ",    "!!float ", "!!seq ",
    "!!map ", "!!binary ", "!custom ", "!<tag:yaml.org,2002:str> "};

}  // namespace

std::string yamlEdit(std::string& text, Rng& rng) {
  const std::vector<Entry> all = entries(text);
  const std::vector<Span> numbers = numberSpans(text, Span{0, text.size()});
  using Edit = std::function<std::string()>;
  const std::vector<Edit> edits{
      [&] {
        if (numbers.empty()) return std::string();
        const Span number = pickOne(rng, numbers);
        text.replace(number.begin, number.size(), pickOne(rng, kBadNumbers));
        return std::string("replace a number");
      },
      [&] {
        if (all.empty()) return std::string();
        const Entry& entry = pickOne(rng, all);
        if (entry.block) {
          text.erase(entry.lines.begin, entry.lines.size());
        } else {
          size_t end = entry.value.end;
          if (end < text.size() && text[end] == ',') end += text.compare(end, 2, ", ") == 0 ? 2 : 1;
          text.erase(entry.key.begin, end - entry.key.begin);
        }
        return std::string("drop a key");
      },
      [&] {
        if (all.empty()) return std::string();
        const Entry& entry = pickOne(rng, all);
        if (entry.block) {
          const std::string own = text.substr(entry.key.begin, entry.lines.end - entry.key.begin);
          const size_t column = entry.key.begin - entry.lines.begin;
          const std::string copy =
              std::string(column, ' ') + own + (own.back() == '\n' ? "" : "\n");
          text.insert(entry.lines.end, copy);
        } else {
          text.insert(entry.value.end,
                      ", " + text.substr(entry.key.begin, entry.value.end - entry.key.begin));
        }
        return std::string("duplicate a key");
      },
      [&] {
        if (all.empty()) return std::string();
        const Entry& entry = pickOne(rng, all);
        text.replace(entry.key.begin, entry.key.size(), pickOne(rng, kKeys));
        return std::string("rename a key");
      },
      [&] {
        if (all.empty()) return std::string();
        const Entry& entry = pickOne(rng, all);
        const std::string value = pickOne(rng, uniformIndex(rng, 2) ? kWrongValues : kOddStrings);
        replaceValue(text, entry, value);
        return std::string("replace a value");
      },
      [&] {
        if (all.empty()) return std::string();
        const Entry& entry = pickOne(rng, all);
        const size_t depth = nestingDepth(rng);
        static const std::vector<std::vector<std::string>> kNestings{
            {"[", "1", "]"}, {"{a: ", "1", "}"}, {"[{a: ", "1", "}]"}, {"[", "", ""}};
        const std::vector<std::string>& nesting = pickOne(rng, kNestings);
        const std::string value = nested(nesting[0], nesting[1], nesting[2], depth);
        replaceValue(text, entry, value);
        return std::string("nest deeply");
      },
      [&] {
        if (all.empty()) return std::string();
        const Entry& entry = pickOne(rng, all);
        if (!entry.block) return std::string();
        const size_t column = entry.key.begin - entry.lines.begin;
        const std::string items = nested("- ", "1", "", std::min<size_t>(nestingDepth(rng), 3000));
        text.replace(entry.value.begin, entry.value.size(),
                     "\n" + std::string(column + 2, ' ') + items + "\n");
        return std::string("nest block lists deeply");
      },
      [&] {
        if (all.size() < 2) return std::string();
        const Entry& a = pickOne(rng, all);
        const Entry& b = pickOne(rng, all);
        if (a.value.end > b.value.begin) return std::string();
        text.replace(b.value.begin, b.value.size(), "*x");
        text.insert(a.value.begin, "&x ");
        return std::string("alias a value");
      },
      [&] {
        if (all.empty()) return std::string();
        const Entry& entry = pickOne(rng, all);
        static const std::vector<std::string> kSelfReferences{"&r [*r]", "&r {a: *r}", "*r",
                                                              "&r [*r, *r]", "&r *r"};
        text.replace(entry.value.begin, entry.value.size(), pickOne(rng, kSelfReferences));
        return std::string("alias a value to itself");
      },
      [&] {
        if (all.empty()) return std::string();
        const Entry& entry = pickOne(rng, all);
        text.insert(entry.value.begin, pickOne(rng, kTags));
        return std::string("tag a value");
      },
      [&] {
        static const std::vector<std::string> kMarkers{"---\n", "...\n", "--- !!map\n",
                                                       "%YAML 1.2\n---\n", "%TAG ! tag:x,2000:\n"};
        const std::vector<Span> lines = lineSpans(text);
        const size_t at = lines.empty() ? 0 : pickOne(rng, lines).begin;
        text.insert(at, pickOne(rng, kMarkers));
        return std::string("insert a document marker");
      },
  };
  return pickOne(rng, edits)();
}

}  // namespace testing
}  // namespace rrt_replanner
