// Reading YAML files field by field, with errors that name file, line and key
// (e.g. "scara.yaml:14: joints[2].limits: lower 1.2 > upper 0.5").
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "file_error.hpp"
#include "name_table.hpp"
#include "number_range.hpp"
#include "text_file.hpp"
#include "yaml_document.hpp"

namespace kinelab {

/// Lists longer than this are refused unless the reader gives its own bound.
inline constexpr std::size_t kMaxListLength = 10'000;

/// A node of a parsed file with its key path ("joints[2].limits") and file, for messages.
class Field {
 public:
  Field(std::shared_ptr<const YamlDocument> document, const YamlNode* node, std::string path, std::string file)
      : document_(std::move(document)), node_(node), path_(std::move(path)), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& message) const;
  int line() const { return node_->line; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  bool isScalar() const { return node_->isScalar(); }
  bool isSequence() const { return node_->isSequence(); }
  bool isMap() const { return node_->isMap(); }

  /// This node must be a map whose keys are all in `allowed`; otherwise names the stray key.
  void expectMap(std::initializer_list<const char*> allowed) const;
  bool has(const char* key) const;
  Field child(const char* key) const;  ///< required key
  Field element(std::size_t index) const;
  /// This node must be a list of at most `max_length` entries.
  std::size_t sequenceSize(std::size_t max_length = kMaxListLength) const;

  double number() const;  ///< finite number
  /// A finite number times `scale` (the file's unit in SI), which must lie within `range` (SI).
  double number(const NumberRange& range, double scale = 1.0) const;
  std::string text() const;  ///< scalar
  /// This node must be a list of `expected_size` entries (read one by one, each with its own unit).
  void expectNumberCount(std::size_t expected_size) const;
  std::vector<double> numbers(std::size_t expected_size) const;  ///< sequence of finite numbers
  /// The same, each times `scale` and within `range`.
  std::vector<double> numbers(std::size_t expected_size, const NumberRange& range, double scale = 1.0) const;
  /// One of `choices`, with the choices listed in the error.
  std::string choice(std::initializer_list<const char*> choices) const;
  /// The value the text names in `table`; else the error lists the table's names.
  template <class Enum, std::size_t N>
  Enum choice(const NameTable<Enum, N>& table) const {
    const std::optional<Enum> value = table.parse(text());
    if (!value) fail(quote(text()) + " is not one of: " + table.list());
    return *value;
  }

 private:
  std::shared_ptr<const YamlDocument> document_;  ///< keeps node_ alive
  const YamlNode* node_;
  std::string path_;
  std::string file_;
};

/// Parses `text` (the content of `file`, for messages) into a root Field; a syntax error becomes a FileError.
Field parseYaml(const std::string& text, const std::string& file, YamlText source = YamlText::File);

/// A file's `units:` (angle deg or rad, length m or mm), as the factors that take its numbers to SI.
struct Units {
  double angle = 1.0;   ///< the file's angle unit in rad
  double length = 1.0;  ///< the file's length unit in m
};
/// `field` as units: a map of `angle` (deg, rad) and `length` (m, mm), both required.
Units readUnits(const Field& field);

/// A point or direction (x, y, z) in units of `scale` m (the file's length unit), in m.
Eigen::Vector3d readPoint(const Field& field, double scale);

/// Runs `build` (a model or path factory that validates its input) and turns its
/// std::invalid_argument into a FileError at `where`: the factory's reason, with the file, line and key.
template <typename Builder>
auto buildAt(const Field& where, Builder&& build) -> decltype(build()) {
  try {
    return build();
  } catch (const std::invalid_argument& e) {
    where.fail(e.what());
  }
}

}  // namespace kinelab
