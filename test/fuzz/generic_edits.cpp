// Edits that know no syntax: bytes flipped, inserted or deleted, lines duplicated, dropped,
// swapped or re-indented, the text truncated, lines spliced in from another corpus file.
#include <cctype>
#include <functional>

#include "fuzz/text_edits.h"

namespace rrt_replanner {
namespace testing {

size_t uniformIndex(Rng& rng, const size_t count) {
  return std::uniform_int_distribution<size_t>(0, count - 1)(rng);
}

std::vector<Span> lineSpans(const std::string& text) {
  std::vector<Span> lines;
  size_t begin = 0;
  while (begin < text.size()) {
    const size_t newline = text.find('\n', begin);
    const size_t end = newline == std::string::npos ? text.size() : newline + 1;
    lines.push_back(Span{begin, end});
    begin = end;
  }
  return lines;
}

std::vector<Span> numberSpans(const std::string& text, const Span within) {
  const auto is_digit = [&](size_t i) {
    return i < within.end && std::isdigit(static_cast<unsigned char>(text[i]));
  };
  std::vector<Span> numbers;
  size_t i = within.begin;
  while (i < within.end) {
    const bool word_before =
        i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
    const bool signed_start = (text[i] == '-' || text[i] == '+' || text[i] == '.') &&
                              (is_digit(i + 1) || (text[i + 1] == '.' && is_digit(i + 2)));
    if (word_before || !(is_digit(i) || signed_start)) {
      ++i;
      continue;
    }
    const auto continues = [&](size_t at) {
      const char c = text[at];
      const bool exponent_sign =
          (c == '-' || c == '+') && (text[at - 1] == 'e' || text[at - 1] == 'E');
      return is_digit(at) || c == '.' || c == 'e' || c == 'E' || exponent_sign;
    };
    size_t end = i + 1;
    while (end < within.end && continues(end)) ++end;
    numbers.push_back(Span{i, end});
    i = end;
  }
  return numbers;
}

std::string nested(const std::string& open, const std::string& inner, const std::string& close,
                   const size_t depth) {
  std::string text;
  text.reserve(depth * (open.size() + close.size()) + inner.size());
  for (size_t i = 0; i < depth; ++i) text += open;
  text += inner;
  for (size_t i = 0; i < depth; ++i) text += close;
  return text;
}

size_t nestingDepth(Rng& rng) {
  static const std::vector<size_t> kDepths{2, 5, 20, 100, 500, 2000, 10000, 100000};
  return pickOne(rng, kDepths);
}

namespace {

// Bytes that matter to one syntax or another, and a few that matter to none.
char interestingByte(Rng& rng) {
  static const std::string kBytes = std::string("\n\r\t :-[]{},#&*!|>'\"%@`<>/=?\\;.0123456789e") +
                                    std::string(1, '\0') + "\x7f\xc3\xff";
  return kBytes[uniformIndex(rng, kBytes.size())];
}

}  // namespace

std::string genericEdit(std::string& text, Rng& rng, const std::vector<std::string>& corpus) {
  const std::vector<Span> lines = lineSpans(text);
  using Edit = std::function<std::string()>;
  const std::vector<Edit> edits{
      [&] {
        if (text.empty()) return std::string();
        text[uniformIndex(rng, text.size())] ^= static_cast<char>(1 << uniformIndex(rng, 8));
        return std::string("flip a bit");
      },
      [&] {
        if (text.empty()) return std::string();
        text[uniformIndex(rng, text.size())] = interestingByte(rng);
        return std::string("overwrite a byte");
      },
      [&] {
        const size_t count = 1 + uniformIndex(rng, 8);
        std::string bytes;
        for (size_t i = 0; i < count; ++i) bytes += interestingByte(rng);
        text.insert(uniformIndex(rng, text.size() + 1), bytes);
        return std::string("insert bytes");
      },
      [&] {
        if (text.empty()) return std::string();
        const size_t at = uniformIndex(rng, text.size());
        text.erase(at, 1 + uniformIndex(rng, 32));
        return std::string("delete bytes");
      },
      [&] {
        text.resize(uniformIndex(rng, text.size() + 1));
        return std::string("truncate");
      },
      [&] {
        if (lines.empty()) return std::string();
        const Span line = pickOne(rng, lines);
        const std::string copy = text.substr(line.begin, line.size());
        text.insert(line.end, copy);
        return std::string("duplicate a line");
      },
      [&] {
        if (lines.empty()) return std::string();
        const Span line = pickOne(rng, lines);
        text.erase(line.begin, line.size());
        return std::string("delete a line");
      },
      [&] {
        if (lines.size() < 2) return std::string();
        const Span a = pickOne(rng, lines);
        const Span b = pickOne(rng, lines);
        const Span first = a.begin < b.begin ? a : b;
        const Span second = a.begin < b.begin ? b : a;
        if (first.begin == second.begin) return std::string();
        const std::string first_text = text.substr(first.begin, first.size());
        const std::string second_text = text.substr(second.begin, second.size());
        text.replace(second.begin, second.size(), first_text);
        text.replace(first.begin, first.size(), second_text);
        return std::string("swap two lines");
      },
      [&] {
        if (lines.empty()) return std::string();
        const Span line = pickOne(rng, lines);
        static const std::vector<std::string> kIndents{" ", "  ", "\t", "    "};
        if (uniformIndex(rng, 2) == 0) {
          text.insert(line.begin, pickOne(rng, kIndents));
        } else if (text[line.begin] == ' ') {
          text.erase(line.begin, 1);
        }
        return std::string("re-indent a line");
      },
      [&] {
        const std::string& other = pickOne(rng, corpus);
        const std::vector<Span> other_lines = lineSpans(other);
        if (other_lines.empty()) return std::string();
        const size_t first = uniformIndex(rng, other_lines.size());
        const size_t last = std::min(other_lines.size() - 1, first + uniformIndex(rng, 6));
        const size_t begin = other_lines[first].begin;
        const std::string chunk = other.substr(begin, other_lines[last].end - begin);
        const size_t at = lines.empty() ? 0 : pickOne(rng, lines).begin;
        text.insert(at, chunk);
        return std::string("splice lines from the corpus");
      },
  };
  return pickOne(rng, edits)();
}

}  // namespace testing
}  // namespace rrt_replanner
