// Edits that know XML well enough to keep most inputs well-formed: attributes removed, duplicated
// or given broken numbers and clashing names; elements duplicated, removed, moved or left
// unclosed; joint and geometry types changed; deep nesting; entities, CDATA and doctypes.
#include <functional>

#include "fuzz/text_edits.h"

namespace rrt_replanner {
namespace testing {
namespace {

// An attribute `name="value"` with its leading space.
struct Attribute {
  Span whole;
  Span name;
  Span value;
};

std::vector<Attribute> attributes(const std::string& text) {
  std::vector<Attribute> found;
  size_t at = 0;
  while ((at = text.find("=\"", at)) != std::string::npos) {
    size_t name_begin = at;
    while (name_begin > 0 && (std::isalnum(static_cast<unsigned char>(text[name_begin - 1])) ||
                              text[name_begin - 1] == '_')) {
      --name_begin;
    }
    const size_t value_end = text.find('"', at + 2);
    if (value_end == std::string::npos) break;
    if (name_begin > 0 && name_begin < at && text[name_begin - 1] == ' ') {
      found.push_back(Attribute{Span{name_begin - 1, value_end + 1}, Span{name_begin, at},
                                Span{at + 2, value_end}});
    }
    at = value_end + 1;
  }
  return found;
}

// An element from its '<' to the '>' that closes it: "<a .../>" or "<a ...> ... </a>".
struct Element {
  std::string tag;
  Span whole;
  Span start_tag;
  Span end_tag;  // empty for "<a/>"
};

std::vector<Element> elements(const std::string& text) {
  std::vector<Element> found;
  for (size_t lt = text.find('<'); lt != std::string::npos; lt = text.find('<', lt + 1)) {
    if (lt + 1 >= text.size() || !std::isalpha(static_cast<unsigned char>(text[lt + 1]))) continue;
    size_t tag_end = lt + 1;
    while (tag_end < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[tag_end])) || text[tag_end] == '_')) {
      ++tag_end;
    }
    const std::string tag = text.substr(lt + 1, tag_end - lt - 1);
    const size_t gt = text.find('>', tag_end);
    if (gt == std::string::npos) break;
    const Span start_tag{lt, gt + 1};
    if (text[gt - 1] == '/') {
      found.push_back(Element{tag, start_tag, start_tag, Span{gt + 1, gt + 1}});
      continue;
    }
    // The matching end tag, counting nested elements of the same name.
    int depth = 1;
    size_t at = gt + 1;
    while (depth > 0) {
      const size_t next = text.find(tag, at);
      if (next == std::string::npos || next < 2) break;
      const bool opens = text[next - 1] == '<' && text.compare(next - 2, 2, "</") != 0;
      const bool closes = text.compare(next - 2, 2, "</") == 0;
      const size_t next_gt = text.find('>', next);
      if (next_gt == std::string::npos) break;
      if (opens && text[next_gt - 1] != '/') ++depth;
      if (closes && --depth == 0) {
        found.push_back(
            Element{tag, Span{lt, next_gt + 1}, start_tag, Span{next - 2, next_gt + 1}});
      }
      at = next_gt + 1;
    }
  }
  return found;
}

const std::vector<std::string> kBadNumbers{"nan",   "NaN",
                                           "-nan",  "inf",
                                           "-inf",  "infinity",
                                           "1e308", "-1e308",
                                           "1e309", "1e-320",
                                           "-1",    "0",
                                           "-0",    "",
                                           "abc",   "0x10",
                                           "1,5",   "1e",
                                           "--1",   "+.5",
                                           "1e30",  "99999999999999999999"};

const std::vector<std::string> kBadValues{"",
                                          " ",
                                          "nan nan nan",
                                          "1 2",
                                          "1 2 3 4",
                                          "1e400 0 0",
                                          "0 0 0 0",
                                          "inf inf inf",
                                          "a b c",
                                          "1e308 1e308 1e308",
                                          "-1 -1 -1",
                                          "0 0 0",
                                          "base_link",
                                          "base_footprint",
                                          "laser",
                                          "front_left_wheel_link",
                                          "fixed",
                                          "continuous",
                                          "floating",
                                          "planar",
                                          "prismatic",
                                          "revolute",
                                          "bogus",
                                          "&amp;",
                                          "&#0;",
                                          "&#x10FFFF;",
                                          "\n",
                                          "package://x.stl",
                                          "0 0 0 1"};

const std::vector<std::string> kTagRenames{
    "box",    "cylinder", "sphere", "mesh",     "link",   "joint", "collision", "geometry",
    "origin", "robot",    "visual", "inertial", "parent", "child", "gazebo",    "x"};

const std::vector<std::string> kOddMarkup{
    "&amp;",
    "&#0;",
    "&#x110000;",
    "&bogus;",
    "<![CDATA[ <robot> ]]>",
    "<!-- -- -->",
    "<?pi data?>",
    "<!DOCTYPE robot [<!ENTITY a \"aaaaaaaaaa\">]>",
    "\xef\xbb\xbf",
    "<",
    ">",
    "\"",
    "</robot>",
    "<robot name=\"second\"/>",
    "<link name=\"base_link\"/>",
    "<joint name=\"j\" type=\"fixed\"><parent link=\"laser\"/><child link=\"base_link\"/></joint>",
    "<link name=\"m\"><collision><geometry><mesh filename=\"m.stl\"/></geometry></collision>"
    "</link>"};

}  // namespace

std::string xmlEdit(std::string& text, Rng& rng) {
  const std::vector<Attribute> attrs = attributes(text);
  const std::vector<Element> elems = elements(text);
  using Edit = std::function<std::string()>;
  const std::vector<Edit> edits{
      [&] {
        if (attrs.empty()) return std::string();
        const Attribute& attr = pickOne(rng, attrs);
        text.erase(attr.whole.begin, attr.whole.size());
        return std::string("remove an attribute");
      },
      [&] {
        if (attrs.empty()) return std::string();
        const Attribute& attr = pickOne(rng, attrs);
        const std::vector<Span> numbers = numberSpans(text, attr.value);
        if (numbers.empty()) return std::string();
        const Span number = pickOne(rng, numbers);
        text.replace(number.begin, number.size(), pickOne(rng, kBadNumbers));
        return std::string("break a number");
      },
      [&] {
        if (attrs.empty()) return std::string();
        const Attribute& attr = pickOne(rng, attrs);
        text.replace(attr.value.begin, attr.value.size(), pickOne(rng, kBadValues));
        return std::string("replace an attribute value");
      },
      [&] {
        if (attrs.size() < 2) return std::string();
        const Attribute& from = pickOne(rng, attrs);
        const Attribute& to = pickOne(rng, attrs);
        const std::string value = text.substr(from.value.begin, from.value.size());
        text.replace(to.value.begin, to.value.size(), value);
        return std::string("copy an attribute value");
      },
      [&] {
        if (attrs.empty()) return std::string();
        const Attribute& attr = pickOne(rng, attrs);
        text.insert(attr.whole.end, text.substr(attr.whole.begin, attr.whole.size()));
        return std::string("duplicate an attribute");
      },
      [&] {
        // A joint's parent or child pointed at another link: loops, links with two parents.
        std::vector<Attribute> links;
        for (const Attribute& attr : attrs) {
          if (text.compare(attr.name.begin, attr.name.size(), "link") == 0) links.push_back(attr);
        }
        if (links.size() < 2) return std::string();
        const Attribute& from = pickOne(rng, links);
        const Attribute& to = pickOne(rng, links);
        text.replace(to.value.begin, to.value.size(),
                     text.substr(from.value.begin, from.value.size()));
        return std::string("rewire a joint");
      },
      [&] {
        // A joint between two links of the file, drawn independently: loops, links that are their
        // own parent or the child of two joints.
        std::vector<std::string> names;
        for (const Element& elem : elems) {
          if (elem.tag != "link") continue;
          const size_t at = text.find("name=\"", elem.start_tag.begin);
          if (at >= elem.start_tag.end) continue;
          const size_t end = text.find('"', at + 6);
          names.push_back(text.substr(at + 6, end - at - 6));
        }
        const size_t at = text.rfind("</robot>");
        if (names.empty() || at == std::string::npos) return std::string();
        const std::string& parent = pickOne(rng, names);
        const std::string& child = pickOne(rng, names);
        text.insert(at, "<joint name=\"fuzz\" type=\"fixed\"><parent link=\"" + parent +
                            "\"/><child link=\"" + child + "\"/></joint>\n");
        return std::string("add a joint");
      },
      [&] {
        if (elems.empty()) return std::string();
        const Element& elem = pickOne(rng, elems);
        text.insert(elem.whole.end, text.substr(elem.whole.begin, elem.whole.size()));
        return std::string("duplicate an element");
      },
      [&] {
        if (elems.empty()) return std::string();
        const Element& elem = pickOne(rng, elems);
        text.erase(elem.whole.begin, elem.whole.size());
        return std::string("remove an element");
      },
      [&] {
        if (elems.size() < 2) return std::string();
        const Element& elem = pickOne(rng, elems);
        const Element& target = pickOne(rng, elems);
        const std::string moved = text.substr(elem.whole.begin, elem.whole.size());
        if (target.whole.begin >= elem.whole.begin && target.whole.begin < elem.whole.end) {
          return std::string();
        }
        text.erase(elem.whole.begin, elem.whole.size());
        const size_t at = target.whole.begin > elem.whole.begin ? target.whole.begin - moved.size()
                                                                : target.whole.begin;
        text.insert(at, moved);
        return std::string("move an element");
      },
      [&] {
        if (elems.empty()) return std::string();
        const Element& elem = pickOne(rng, elems);
        if (elem.end_tag.size() == 0) return std::string();
        text.erase(elem.end_tag.begin, elem.end_tag.size());
        return std::string("remove an end tag");
      },
      [&] {
        if (elems.empty()) return std::string();
        const Element& elem = pickOne(rng, elems);
        const std::string tag = pickOne(rng, kTagRenames);
        if (elem.end_tag.size() > 0) {
          text.replace(elem.end_tag.begin + 2, elem.tag.size(), tag);
        }
        text.replace(elem.start_tag.begin + 1, elem.tag.size(), tag);
        return std::string("rename an element");
      },
      [&] {
        if (elems.empty()) return std::string();
        const Element& elem = pickOne(rng, elems);
        const size_t depth = nestingDepth(rng);
        static const std::vector<std::vector<std::string>> kNestings{
            {"<a>", "</a>"},
            {"<link name=\"n\">", "</link>"},
            {"<robot>", "</robot>"},
            {"<a>", ""}};
        const std::vector<std::string>& nesting = pickOne(rng, kNestings);
        text.insert(elem.whole.begin, nested(nesting[0], "", nesting[1], depth));
        return std::string("nest deeply");
      },
      [&] {
        const size_t at = elems.empty() ? 0 : pickOne(rng, elems).whole.begin;
        text.insert(at, pickOne(rng, kOddMarkup));
        return std::string("insert odd markup");
      },
  };
  return pickOne(rng, edits)();
}

}  // namespace testing
}  // namespace rrt_replanner
