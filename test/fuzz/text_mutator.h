// Seeded mutations of loader inputs for the fuzz test of the world and URDF loaders. A mutated
// input is a corpus file with a few edits stacked on it: generic byte and line edits, and edits
// that know the syntax (YAML: numbers made NaN, infinite, negative or huge, keys dropped,
// duplicated or renamed, values of the wrong type, deep nesting, anchors; XML: attributes removed,
// numbers broken, elements duplicated or removed, names made to clash, deep nesting). Most edits
// keep the text parsable, so that inputs reach the loaders' own checks rather than stopping at
// the parser. All randomness comes from the caller's generator.
#pragma once

#include <random>
#include <string>
#include <vector>

namespace rrt_replanner {
namespace testing {

enum class Syntax { kYaml, kXml };

struct MutatedInput {
  std::string text;
  std::string recipe;  // the corpus file and the edits applied, for failure reports
};

class TextMutator {
 public:
  struct CorpusFile {
    std::string name;
    std::string text;
  };

  TextMutator(Syntax syntax, std::vector<CorpusFile> corpus);

  // One corpus file, drawn at random, with one to four edits.
  MutatedInput next(std::mt19937_64& rng) const;

 private:
  // Applies one edit drawn at random and returns its name.
  std::string mutateOnce(std::string& text, std::mt19937_64& rng) const;

  Syntax syntax_;
  std::vector<CorpusFile> corpus_;
  std::vector<std::string> corpus_texts_;  // for splicing lines of one file into another
};

}  // namespace testing
}  // namespace rrt_replanner
