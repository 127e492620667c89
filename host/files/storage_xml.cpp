#include "host/files/storage_xml.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <string_view>
#include <vector>

namespace dualeye {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':';
}

class XmlReader {
 public:
  explicit XmlReader(std::string_view text) : text_(text) {}

  YAML::Node document() {
    skip_misc();
    if (starts_with("<?xml")) skip_past("?>", "unterminated <?xml ...?> declaration");
    skip_misc();
    if (!starts_with("<")) fail("expected the <opencv_storage> element");
    const Element root = element(1);
    if (root.name != "opencv_storage") fail("the root element is <" + root.name + ">, expected <opencv_storage>");
    skip_misc();
    if (pos_ < text_.size()) fail("text after </opencv_storage>");
    return root.value.IsNull() ? YAML::Node(YAML::NodeType::Map) : root.value;
  }

 private:
  struct Element {
    std::string name;
    YAML::Node value;
  };

  [[noreturn]] void fail(const std::string& what) const {
    const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(pos_), '\n');
    throw XmlSyntaxError(static_cast<int>(line), what);
  }
  bool starts_with(std::string_view prefix) const { return text_.substr(pos_).starts_with(prefix); }
  void skip_spaces() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }
  void skip_past(std::string_view end, const char* unterminated) {
    const std::size_t at = text_.find(end, pos_);
    if (at == std::string_view::npos) fail(unterminated);
    pos_ = at + end.size();
  }
  // Spaces and comments between elements.
  void skip_misc() {
    for (skip_spaces(); starts_with("<!--"); skip_spaces()) skip_past("-->", "unterminated comment");
  }

  std::string name() {
    if (pos_ >= text_.size() || !is_name_start(text_[pos_])) fail("expected an element name");
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }

  // Attributes are read and dropped: OpenCV's type_id="opencv-matrix" only repeats what the children say.
  void attributes() {
    for (skip_spaces(); pos_ < text_.size() && is_name_start(text_[pos_]); skip_spaces()) {
      name();
      skip_spaces();
      if (!starts_with("=")) fail("expected = after an attribute name");
      ++pos_;
      skip_spaces();
      if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\'')) fail("expected a quoted attribute value");
      const char quote = text_[pos_++];
      const std::size_t end = text_.find(quote, pos_);
      if (end == std::string_view::npos) fail("unterminated attribute value");
      pos_ = end + 1;
    }
  }

  Element element(int depth) {
    if (depth > kMaxXmlDepth) fail("elements nested deeper than " + std::to_string(kMaxXmlDepth));
    ++pos_;  // '<'
    Element e{name(), YAML::Node()};
    attributes();
    if (starts_with("/>")) {
      pos_ += 2;
      return e;
    }
    if (!starts_with(">")) fail("expected > to close <" + e.name);
    ++pos_;
    e.value = content(e.name, depth);
    return e;
  }

  // Child elements make a map (or, all named "_", a sequence); text makes a scalar or a list; not both.
  YAML::Node content(const std::string& parent, int depth) {
    std::string text;
    std::vector<Element> children;
    for (;;) {
      if (pos_ >= text_.size()) fail("<" + parent + "> is not closed");
      if (starts_with("<!--")) {
        skip_past("-->", "unterminated comment");
      } else if (starts_with("</")) {
        pos_ += 2;
        if (name() != parent) fail("</...> does not close <" + parent + ">");
        skip_spaces();
        if (!starts_with(">")) fail("expected > after </" + parent);
        ++pos_;
        break;
      } else if (starts_with("<")) {
        children.push_back(element(depth + 1));
      } else {
        text += character();
      }
    }
    const bool has_text = std::any_of(text.begin(), text.end(), [](char c) { return !is_space(c); });
    if (has_text && !children.empty()) fail("<" + parent + "> mixes text and elements");
    if (!children.empty()) return node_of(children);
    return has_text ? node_of(text) : YAML::Node();
  }

  // One character of text, with the five predefined entities decoded.
  std::string character() {
    if (text_[pos_] != '&') return std::string(1, text_[pos_++]);
    static constexpr std::pair<std::string_view, char> kEntities[] = {
        {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
    for (const auto& [entity, c] : kEntities)
      if (starts_with(entity)) {
        pos_ += entity.size();
        return std::string(1, c);
      }
    fail("unknown entity (only &lt; &gt; &amp; &quot; &apos;)");
  }

  YAML::Node node_of(const std::vector<Element>& children) const {
    const bool sequence = std::all_of(children.begin(), children.end(), [](const Element& e) { return e.name == "_"; });
    YAML::Node node(sequence ? YAML::NodeType::Sequence : YAML::NodeType::Map);
    std::set<std::string> keys;  // yaml-cpp's own lookup is linear: a set keeps a large file linear too
    for (const Element& child : children) {
      if (sequence) {
        node.push_back(child.value);
        continue;
      }
      if (!keys.insert(child.name).second) fail("key <" + child.name + "> appears twice");
      node.force_insert(child.name, child.value);
    }
    return node;
  }

  // One word is a scalar; several, separated by spaces, are a list; a quoted text is one scalar.
  static YAML::Node node_of(const std::string& text) {
    std::vector<std::string> words;
    const auto first = text.find_first_not_of(" \t\r\n"), last = text.find_last_not_of(" \t\r\n");
    const std::string trimmed = text.substr(first, last - first + 1);
    if (trimmed.size() >= 2 && trimmed.front() == '"' && trimmed.back() == '"')
      return YAML::Node(trimmed.substr(1, trimmed.size() - 2));
    for (std::size_t i = 0; i < trimmed.size();) {
      const std::size_t end = std::min(trimmed.find_first_of(" \t\r\n", i), trimmed.size());
      words.push_back(trimmed.substr(i, end - i));
      i = trimmed.find_first_not_of(" \t\r\n", end);
    }
    if (words.size() == 1) return YAML::Node(words.front());
    YAML::Node list(YAML::NodeType::Sequence);
    for (const std::string& word : words) list.push_back(word);
    return list;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

YAML::Node parse_storage_xml(const std::string& text) { return XmlReader(text).document(); }

}  // namespace dualeye
