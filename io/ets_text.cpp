// The text form of one elementary transform.
#include "ets_text.hpp"

#include "decimal_text.hpp"

#include <charconv>
#include <cmath>

namespace kinelab {
namespace {

bool isNameStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool isNamePart(char c) { return isNameStart(c) || (c >= '0' && c <= '9'); }
bool isNumberPart(char c) { return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'; }

/// Reads the text left to right; each step either advances or records the first problem.
class Scanner {
 public:
  explicit Scanner(const std::string& text) : text_(text) {}

  bool failed() const { return !problem_.empty(); }
  const std::string& problem() const { return problem_; }
  bool atEnd() {
    skipSpaces();
    return at_ == text_.size();
  }
  char peek() {
    skipSpaces();
    return at_ < text_.size() ? text_[at_] : '\0';
  }

  /// The next character if it is one of `choices`, else a problem naming `what`.
  char take(const char* choices, const char* what) {
    const char c = peek();
    for (const char* k = choices; *k; ++k) {
      if (c == *k && c != '\0') {
        ++at_;
        return c;
      }
    }
    fail(std::string("expected ") + what);
    return '\0';
  }

  std::string name() {
    skipSpaces();
    const std::size_t start = at_;
    while (at_ < text_.size() && isNamePart(text_[at_])) ++at_;
    return text_.substr(start, at_ - start);
  }

  /// A decimal number with an optional sign; `sign` (+1 or -1) has been read already when given.
  double number(double sign = 1.0) {
    skipSpaces();
    const std::size_t start = at_;
    if (at_ < text_.size() && (text_[at_] == '+' || text_[at_] == '-')) ++at_;
    while (at_ < text_.size() && isNumberPart(text_[at_]) && !(text_[at_] == '+' || text_[at_] == '-')) {
      // A sign inside a number only follows its exponent's e.
      if ((text_[at_] == 'e' || text_[at_] == 'E') && at_ + 1 < text_.size() &&
          (text_[at_ + 1] == '+' || text_[at_ + 1] == '-'))
        ++at_;
      ++at_;
    }
    const char* first = text_.data() + start;
    const char* last = text_.data() + at_;
    if (first != last && *first == '+') ++first;
    double value = 0.0;
    const auto [end, error] = parseDouble(first, last, value);
    if (first == last || end != last || (error != std::errc() && error != std::errc::result_out_of_range)) {
      at_ = start;
      fail("expected a number");
      return 0.0;
    }
    if (error == std::errc::result_out_of_range || !std::isfinite(value)) {
      at_ = start;
      fail("the number must be finite");
      return 0.0;
    }
    return sign * value;
  }

  void fail(const std::string& what) {
    if (failed()) return;
    problem_ = what + (at_ < text_.size() ? " at character " + std::to_string(at_ + 1) : " at the end");
  }

 private:
  void skipSpaces() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t')) ++at_;
  }

  const std::string& text_;
  std::size_t at_ = 0;
  std::string problem_;
};

}  // namespace

EtsParse parseEtsFactor(const std::string& text) {
  Scanner scan(text);
  EtsFactorText factor;
  const char kind = scan.take("RrTt", "R (rotation) or t (translation)");
  factor.rotation = kind == 'R' || kind == 'r';
  const char axis = scan.failed() ? 'x' : scan.take("xyz", "an axis x, y or z");
  factor.axis = static_cast<Axis>(axis == '\0' ? 0 : axis - 'x');
  if (!scan.failed()) scan.take("(", "'('");
  if (!scan.failed()) {
    if (isNameStart(scan.peek())) {
      factor.joint = scan.name();
      if (scan.peek() == '+' || scan.peek() == '-') {
        const double sign = scan.take("+-", "") == '-' ? -1.0 : 1.0;
        factor.value = scan.number(sign);
      }
    } else {
      factor.value = scan.number();
    }
  }
  if (!scan.failed()) scan.take(")", factor.joint.empty() ? "')'" : "')' or + or - and an offset");
  if (!scan.failed() && !scan.atEnd()) scan.fail("nothing may follow ')'");
  if (scan.failed()) return {std::nullopt, scan.problem()};
  return {factor, ""};
}

}  // namespace kinelab
