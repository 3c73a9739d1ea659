// YAML text into plain nodes, through yaml-cpp's event stream, refusing what it would accept silently.
#include "yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <optional>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "file_error.hpp"

namespace kinelab {

const YamlNode* YamlNode::find(const std::string& key) const {
  for (const YamlMapEntry& entry : entries)
    if (entry.key == key) return entry.value;
  return nullptr;
}

namespace {

int markLine(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

/// One collection being filled: for a map, whether the next node is a key, and the keys so far.
struct OpenCollection {
  YamlNode* node = nullptr;
  bool expecting_key = true;
  std::string key;
  int key_line = 0;
  std::unordered_map<std::string, int> key_lines;  ///< each key and its line
};

class TreeBuilder final : public YAML::EventHandler {
 public:
  TreeBuilder(YamlDocument& document, std::string file, YamlText source)
      : document_(document), file_(std::move(file)), numbered_(source == YamlText::File) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    // At once: a file of a million '---' lines would otherwise build a million documents.
    if (documents_++ > 0)
      fail(lineOf(mark), "",
           "a second YAML document starts here (after a '---' line, or where a top-level list ends); a file holds one");
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (keyExpected()) refuse(lineOf(mark), keyPath(""), "a key is missing or null here; keys are plain names");
    add(newNode(YamlNode::Kind::Null, mark, anchor));
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (keyExpected())
      return refuse(lineOf(mark), keyPath(""), "an alias (*name) cannot be a key; keys are plain names");
    if (anchor >= anchors_.size() || anchors_[anchor] == nullptr)
      return refuse(lineOf(mark), keyPath(""), "the alias names no anchor (&name) above it");
    for (const OpenCollection& open : stack_)
      if (open.node == anchors_[anchor])
        return refuse(lineOf(mark), keyPath(""), "the alias refers to the list or map that contains it");
    add(anchors_[anchor]);
  }

  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    if (keyExpected()) {
      OpenCollection& map = stack_.back();
      if (const auto [first, fresh] = map.key_lines.emplace(value, lineOf(mark)); !fresh)
        refuse(lineOf(mark), keyPath(value),
               "given twice in one map" +
                   (numbered_ ? " (first at line " + std::to_string(first->second) + ")" : std::string()) +
                   "; keep one");
      map.key = value;
      map.key_line = lineOf(mark);
      map.expecting_key = false;
      // An anchored key ("&k name: ...") may be named by an alias later: it gets a node of its own.
      if (anchor != YAML::NullAnchor) newNode(YamlNode::Kind::Scalar, mark, anchor)->scalar = value;
      return;
    }
    YamlNode* node = newNode(YamlNode::Kind::Scalar, mark, anchor);
    node->scalar = value;
    add(node);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(YamlNode::Kind::Sequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(YamlNode::Kind::Map, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 public:
  /// The first structural problem, once yaml-cpp has read the whole file without a syntax error.
  void throwRefusal() const {
    if (refusal_) throw *refusal_;
  }

 private:
  /// Limits stop the parse at once (they bound memory and yaml-cpp's recursion).
  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
    throw FileError(file_, line, key, message);
  }
  /// Structural problems are kept while the parse goes on, so that a syntax error further on (an
  /// unclosed '{' shows first as a strange key) is the one reported; the first is reported after.
  void refuse(int line, const std::string& key, const std::string& message) {
    if (!refusal_) refusal_ = FileError(file_, line, key, message);
  }

  /// The key path of the collection being filled ("joints[2].limits"), and `key` below it.
  std::string keyPath(const std::string& key) const {
    std::string path;
    for (std::size_t k = 1; k < stack_.size(); ++k) {
      const YamlNode& parent = *stack_[k - 1].node;
      if (parent.isMap())
        path += (path.empty() ? "" : ".") + parent.entries.back().key;
      else
        path += "[" + std::to_string(parent.items.size() - 1) + "]";
    }
    if (!key.empty()) path += (path.empty() ? "" : ".") + key;
    return path;
  }

  /// The mark's 1-based line, or 0 for generated text.
  int lineOf(const YAML::Mark& mark) const { return numbered_ ? markLine(mark) : 0; }

  bool keyExpected() const { return !stack_.empty() && stack_.back().node->isMap() && stack_.back().expecting_key; }

  YamlNode* newNode(YamlNode::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (document_.nodes.size() >= kMaxYamlNodes)
      fail(lineOf(mark), keyPath(""),
           "more than " + std::to_string(kMaxYamlNodes) + " values: too large for a Kinelab file");
    YamlNode& node = document_.nodes.emplace_back();
    node.kind = kind;
    node.line = lineOf(mark);
    if (anchor != YAML::NullAnchor) {
      if (anchor >= anchors_.size()) anchors_.resize(anchor + 1, nullptr);
      anchors_[anchor] = &node;
    }
    return &node;
  }

  void open(YamlNode::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (keyExpected()) refuse(lineOf(mark), keyPath(""), "a key must be a plain name, not a list or a map");
    if (static_cast<int>(stack_.size()) >= kMaxYamlDepth)  // no key path: it would be kMaxYamlDepth levels long
      fail(lineOf(mark), "", "lists and maps nest more than " + std::to_string(kMaxYamlDepth) + " levels deep here");
    YamlNode* node = newNode(kind, mark, anchor);
    add(node);
    stack_.emplace_back().node = node;
  }

  void close() { stack_.pop_back(); }

  /// Puts a finished (or just opened) node where it belongs: the root, a list element or a map value.
  void add(const YamlNode* node) {
    if (stack_.empty()) {
      document_.root = node;
      return;
    }
    OpenCollection& parent = stack_.back();
    if (parent.node->isSequence()) {
      parent.node->items.push_back(node);
    } else {
      parent.node->entries.push_back({std::move(parent.key), parent.key_line, node});
      parent.expecting_key = true;
    }
  }

  YamlDocument& document_;
  std::string file_;
  bool numbered_;  ///< whether nodes and messages carry line numbers
  std::optional<FileError> refusal_;
  std::vector<OpenCollection> stack_;
  std::vector<const YamlNode*> anchors_;
  int documents_ = 0;
};

/// yaml-cpp's syntax messages in Kinelab's words, with what usually causes them.
std::string syntaxMessage(const std::string& yaml_message) {
  static const std::pair<const char*, const char*> kMessages[] = {
      {YAML::ErrorMsg::END_OF_MAP, "a map ends unexpectedly: check the indentation of the lines here"},
      {YAML::ErrorMsg::END_OF_MAP_FLOW, "a '{' map is not closed with '}'"},
      {YAML::ErrorMsg::END_OF_SEQ, "a list ends unexpectedly: check the indentation of the '-' lines here"},
      {YAML::ErrorMsg::END_OF_SEQ_FLOW, "a '[' list is not closed with ']'"},
      {YAML::ErrorMsg::FLOW_END, "a ']' or '}' closes nothing here"},
      {YAML::ErrorMsg::BLOCK_ENTRY, "a '-' list entry is not where a list can be (check the indentation)"},
      {YAML::ErrorMsg::MAP_KEY, "a key is not where a map can be (check the indentation)"},
      {YAML::ErrorMsg::MAP_VALUE,
       "a 'key: value' is not where a map can be (check the indentation, or quote a value that holds ': ')"},
      {YAML::ErrorMsg::TAB_IN_INDENTATION, "a tab in the indentation: indent with spaces"},
      {YAML::ErrorMsg::EOF_IN_SCALAR, "a quoted text is not closed before the end of the file"},
      {YAML::ErrorMsg::DOC_IN_SCALAR, "a '---' or '...' inside a quoted text"},
      {YAML::ErrorMsg::CHAR_IN_SCALAR, "a character that cannot appear here in a value"},
      {YAML::ErrorMsg::UNKNOWN_TOKEN, "text that is not YAML"},
      {YAML::ErrorMsg::UNKNOWN_ANCHOR, "the alias (*name) names no anchor (&name) above it"},
      {YAML::ErrorMsg::ALIAS_NOT_FOUND, "'*' must be followed by an anchor name"},
      {YAML::ErrorMsg::ANCHOR_NOT_FOUND, "'&' must be followed by an anchor name"},
      {YAML::ErrorMsg::MULTIPLE_ANCHORS, "a value has two anchors (&name)"},
      {YAML::ErrorMsg::MULTIPLE_TAGS, "a value has two tags (!tag)"},
      {YAML::ErrorMsg::ALIAS_CONTENT, "an alias (*name) cannot have a value of its own"},
      {YAML::ErrorMsg::INVALID_HEX, "a bad \\x, \\u or \\U escape in a quoted text"},
      {YAML::ErrorMsg::INVALID_ESCAPE, "an unknown '\\' escape in a quoted text"},
      {YAML::ErrorMsg::INVALID_UNICODE, "a '\\u' escape that is not a Unicode character"},
      {YAML::ErrorMsg::ZERO_INDENT_IN_BLOCK, "a '|' or '>' text block needs its lines indented"},
      {YAML::ErrorMsg::CHAR_IN_BLOCK, "a character that cannot follow '|' or '>'"},
      {YAML::ErrorMsg::SINGLE_QUOTED_CHAR, "a single-quoted text holds a character that must be escaped"},
  };
  for (const auto& [theirs, ours] : kMessages)
    if (yaml_message.rfind(theirs, 0) == 0) return ours;
  return "this is not valid YAML here";
}

}  // namespace

std::shared_ptr<const YamlDocument> parseYamlDocument(const std::string& text, const std::string& file,
                                                      YamlText source) {
  auto document = std::make_shared<YamlDocument>();
  std::istringstream stream(text);
  try {
    YAML::Parser parser(stream);
    TreeBuilder builder(*document, file, source);
    while (parser.HandleNextDocument(builder)) {
    }
    builder.throwRefusal();
  } catch (const YAML::Exception& e) {
    throw FileError(file, source == YamlText::File ? markLine(e.mark) : 0, "", "YAML syntax: " + syntaxMessage(e.msg));
  }
  if (document->root == nullptr) document->root = &document->nodes.emplace_back();  // an empty file
  return document;
}

}  // namespace kinelab
