// Reading YAML files field by field, with errors that name file, line and key.
#include "yaml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "angles.hpp"

namespace kinelab {

namespace {

/// A key path for a message: a key tens of thousands of characters long is cut short.
std::string shortKey(const std::string& key) { return key.size() <= 120 ? key : key.substr(0, 117) + "..."; }

}  // namespace

FileError::FileError(const std::string& file, int line, const std::string& key, const std::string& message)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                         (key.empty() ? "" : shortKey(key) + ": ") + message) {}

std::string escapedControls(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '\n')
      escaped += "\\n";
    else if (c == '\t')
      escaped += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      escaped += "\\x" + std::string(1, "0123456789abcdef"[(c >> 4) & 15]) + "0123456789abcdef"[c & 15];
    else
      escaped += c;
  }
  return escaped;
}

std::string quote(const std::string& text) {
  constexpr std::size_t kShown = 48;
  const std::string shown = escapedControls(text.substr(0, kShown));
  if (text.size() <= kShown) return "'" + shown + "'";
  return "'" + shown + "...' (" + std::to_string(text.size()) + " characters)";
}

namespace {

std::string joined(std::initializer_list<const char*> names) {
  std::string list;
  for (const char* name : names) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

/// A YAML scalar as a number: YAML's .inf/.nan spellings, else Kinelab's one number parser.
std::optional<double> yamlNumber(const std::string& text) {
  static const std::pair<const char*, double> kSpecial[] = {
      {".inf", INFINITY}, {"+.inf", INFINITY},  {"-.inf", -INFINITY}, {".Inf", INFINITY}, {"-.Inf", -INFINITY},
      {".INF", INFINITY}, {"-.INF", -INFINITY}, {".nan", NAN},        {".NaN", NAN},      {".NAN", NAN}};
  for (const auto& [spelling, value] : kSpecial)
    if (text == spelling) return value;
  return parseNumber(text);
}

}  // namespace

void Field::fail(const std::string& message) const { throw FileError(file_, line(), path_, message); }

void Field::expectMap(std::initializer_list<const char*> allowed) const {
  if (!isMap()) fail("expected a map of keys (allowed here: " + joined(allowed) + ")");
  for (const YamlMapEntry& entry : node_->entries) {
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return entry.key == a; })) {
      const std::string where = path_.empty() ? entry.key : path_ + "." + entry.key;
      throw FileError(file_, entry.key_line, where, "unknown key (allowed here: " + joined(allowed) + ")");
    }
  }
}

bool Field::has(const char* key) const { return node_->find(key) != nullptr; }

Field Field::child(const char* key) const {
  if (!isMap()) fail("expected a map of keys");
  const std::string where = path_.empty() ? key : path_ + "." + key;
  const YamlNode* value = node_->find(key);
  if (value == nullptr || value->isNull())
    throw FileError(file_, value ? value->line : line(), where, "missing (required)");
  return Field(document_, value, where, file_);
}

std::size_t Field::sequenceSize(std::size_t max_length) const {
  if (!isSequence()) fail("expected a list");
  if (node_->items.size() > max_length)
    fail("a list of " + std::to_string(node_->items.size()) + " entries; at most " + std::to_string(max_length) +
         " here");
  return node_->items.size();
}

Field Field::element(std::size_t index) const {
  if (!isSequence() || index >= node_->items.size())
    fail("expected a list of at least " + std::to_string(index + 1) + " entries");
  return Field(document_, node_->items[index], path_ + "[" + std::to_string(index) + "]", file_);
}

double Field::number() const {
  if (!isScalar()) fail("expected a number");
  const std::optional<double> value = yamlNumber(node_->scalar);
  if (!value) fail("expected a number, got " + quote(node_->scalar));
  if (!std::isfinite(*value)) fail("must be a finite number, got " + quote(node_->scalar));
  return *value;
}

double Field::number(const NumberRange& range, double scale) const {
  const double value = number() * scale;
  if (const std::string problem = rangeProblem(range, value); !problem.empty()) fail(problem);
  return value;
}

std::string Field::text() const {
  if (!isScalar()) fail("expected a single value");
  return node_->scalar;
}

void Field::expectNumberCount(std::size_t expected_size) const {
  if (!isSequence() || node_->items.size() != expected_size)
    fail("expected a list of " + std::to_string(expected_size) + " numbers");
}

std::vector<double> Field::numbers(std::size_t expected_size) const {
  expectNumberCount(expected_size);
  std::vector<double> values;
  for (std::size_t i = 0; i < expected_size; ++i) values.push_back(element(i).number());
  return values;
}

std::vector<double> Field::numbers(std::size_t expected_size, const NumberRange& range, double scale) const {
  expectNumberCount(expected_size);
  std::vector<double> values;
  for (std::size_t i = 0; i < expected_size; ++i) values.push_back(element(i).number(range, scale));
  return values;
}

std::string Field::choice(std::initializer_list<const char*> choices) const {
  const std::string value = text();
  for (const char* c : choices)
    if (value == c) return value;
  fail(quote(value) + " is not one of: " + joined(choices));
}

Field parseYaml(const std::string& text, const std::string& file, YamlText source) {
  std::shared_ptr<const YamlDocument> document = parseYamlDocument(text, file, source);
  const YamlNode* root = document->root;
  return Field(std::move(document), root, "", file);
}

Units readUnits(const Field& field) {
  field.expectMap({"angle", "length"});
  Units units;
  units.angle = field.child("angle").choice({"deg", "rad"}) == "deg" ? degToRad(1.0) : 1.0;
  units.length = field.child("length").choice({"m", "mm"}) == "mm" ? 1e-3 : 1.0;
  return units;
}

Eigen::Vector3d readPoint(const Field& field, double scale) {
  const std::vector<double> v = field.numbers(3, ranges::kLength, scale);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace kinelab
