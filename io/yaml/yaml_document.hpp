// A YAML file as a small tree of plain nodes (null, scalar, sequence, map), each with its line.
// Built from yaml-cpp's event stream so that what yaml-cpp would accept silently is refused with
// the file and the line: a key given twice (block or flow map), a key that is not a plain scalar,
// nesting deeper than kMaxYamlDepth, more than kMaxYamlNodes nodes, a second document.
// yaml-cpp stays inside io/: this file's .cpp reads through its events, yaml_emit.hpp writes
// through its emitter; both sit in io/yaml/, which only io/ has on its include path.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace kinelab {

/// Nesting deeper than this is refused: Kinelab's files nest 5 levels at most.
inline constexpr int kMaxYamlDepth = 64;
/// More nodes than this are refused before they are built: a scene of 10,000 waypoints has ~100,000.
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

struct YamlNode;

struct YamlMapEntry {
  std::string key;
  int key_line = 0;  ///< 1-based
  const YamlNode* value = nullptr;
};

struct YamlNode {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  int line = 0;                        ///< 1-based line where the node starts
  std::string scalar;                  ///< Scalar: its text
  std::vector<const YamlNode*> items;  ///< Sequence: its elements
  std::vector<YamlMapEntry> entries;   ///< Map: its entries, in file order, keys unique

  bool isNull() const { return kind == Kind::Null; }
  bool isScalar() const { return kind == Kind::Scalar; }
  bool isSequence() const { return kind == Kind::Sequence; }
  bool isMap() const { return kind == Kind::Map; }
  /// The value of `key` in a map, or nullptr (also for a node that is not a map).
  const YamlNode* find(const std::string& key) const;
};

/// The nodes of one file. An alias points at its anchor's node, so nothing is copied.
struct YamlDocument {
  std::deque<YamlNode> nodes;  ///< stable addresses while the tree grows
  const YamlNode* root = nullptr;
};

/// Where parsed text comes from: a file the user wrote, whose lines the messages name, or text a
/// program wrote from the user's values (a Python call's keywords as JSON), where a line would
/// count lines the user never saw: its nodes have line 0 and the messages name the key alone.
enum class YamlText { File, Generated };

/// Parses `text`; `file` names it in messages. Throws FileError("file:line: reason") for any YAML
/// problem, in Kinelab's words. An empty file gives a Null root.
std::shared_ptr<const YamlDocument> parseYamlDocument(const std::string& text, const std::string& file,
                                                      YamlText source = YamlText::File);

}  // namespace kinelab
