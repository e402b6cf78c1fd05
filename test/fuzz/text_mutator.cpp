#include "fuzz/text_mutator.h"

#include <stdexcept>

#include "fuzz/text_edits.h"

namespace rrt_replanner {
namespace testing {
namespace {

constexpr size_t kMaxEdits = 4;
// Structure-aware edits scan the text for keys or elements, which is slow on the huge inputs a
// deep nesting makes; those get generic edits only.
constexpr size_t kMaxStructuredSize = 16 * 1024;

}  // namespace

TextMutator::TextMutator(const Syntax syntax, std::vector<CorpusFile> corpus)
    : syntax_(syntax), corpus_(std::move(corpus)) {
  if (corpus_.empty()) throw std::invalid_argument("TextMutator needs at least one corpus file");
  for (const CorpusFile& file : corpus_) corpus_texts_.push_back(file.text);
}

MutatedInput TextMutator::next(Rng& rng) const {
  const CorpusFile& seed = pickOne(rng, corpus_);
  MutatedInput input{seed.text, seed.name + ":"};
  const size_t edits = 1 + uniformIndex(rng, kMaxEdits);
  for (size_t i = 0; i < edits; ++i) input.recipe += " " + mutateOnce(input.text, rng) + ";";
  return input;
}

std::string TextMutator::mutateOnce(std::string& text, Rng& rng) const {
  // An edit may find nothing to change (no number left, say): draw again, a few times.
  for (int attempt = 0; attempt < 8; ++attempt) {
    const bool structured = text.size() <= kMaxStructuredSize && uniformIndex(rng, 10) < 7;
    const std::string name = !structured                ? genericEdit(text, rng, corpus_texts_)
                             : syntax_ == Syntax::kYaml ? yamlEdit(text, rng)
                                                        : xmlEdit(text, rng);
    if (!name.empty()) return name;
  }
  return "nothing";
}

}  // namespace testing
}  // namespace rrt_replanner
