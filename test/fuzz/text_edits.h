// The edits the fuzz test's TextMutator draws from: generic ones on bytes and lines, and ones that
// know YAML or XML. Each edit draws everything from the generator it is given, changes `text` in
// place and returns a short name for failure reports ("" when it found nothing to edit).
#pragma once

#include <random>
#include <string>
#include <vector>

namespace rrt_replanner {
namespace testing {

using Rng = std::mt19937_64;

// Half-open byte range [begin, end) of a text.
struct Span {
  size_t begin{0};
  size_t end{0};
  size_t size() const { return end - begin; }
};

// Uniform in [0, count); count must be positive.
size_t uniformIndex(Rng& rng, size_t count);

template <typename T>
const T& pickOne(Rng& rng, const std::vector<T>& items) {
  return items[uniformIndex(rng, items.size())];
}

// Every line with its newline.
std::vector<Span> lineSpans(const std::string& text);

// Tokens that read as numbers ("-1", "0.5", "1e-3") inside `within`.
std::vector<Span> numberSpans(const std::string& text, Span within);

// `depth` copies of `open`, then `inner`, then `depth` copies of `close`.
std::string nested(const std::string& open, const std::string& inner, const std::string& close,
                   size_t depth);

// A nesting depth for deep-nesting edits: mostly modest, sometimes far beyond any parser's limit.
size_t nestingDepth(Rng& rng);

std::string genericEdit(std::string& text, Rng& rng, const std::vector<std::string>& corpus);
std::string yamlEdit(std::string& text, Rng& rng);
std::string xmlEdit(std::string& text, Rng& rng);

}  // namespace testing
}  // namespace rrt_replanner
