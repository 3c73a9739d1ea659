// A recursive-descent reader of LaTeX math: a row is atoms until a closing brace, &, \\, \right or
// \end; each atom may carry a subscript and a superscript.
#include "math_reader.hpp"

#include <cctype>
#include <string>

#include "math_symbols.hpp"

namespace kinelab::typeset {
namespace {

constexpr std::string_view kKnown =
    "Greek letters, \\sin-like functions, \\times \\cdot \\pm \\leq \\geq \\to, spaces, \\frac, \\sqrt, \\dot, "
    "\\text, \\mathrm, \\operatorname, \\left...\\right and the bmatrix, pmatrix, matrix and aligned environments";

Node leaf(NodeKind kind, std::string text) {
  Node n;
  n.kind = kind;
  n.text = std::move(text);
  return n;
}

class Reader {
 public:
  explicit Reader(std::string_view latex) : s_(latex) {}

  Node document() {
    Node row = readRow(0);
    if (!atEnd()) fail(std::string("unexpected '") + s_[i_] + "'");
    return row;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { failAt(i_, why); }
  [[noreturn]] static void failAt(std::size_t at, const std::string& why) {
    throw MathSyntaxError("column " + std::to_string(at + 1) + ": " + why);
  }
  bool atEnd() const { return i_ >= s_.size(); }
  void skipSpaces() {
    while (!atEnd() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool startsWith(std::string_view word) const { return s_.substr(i_, word.size()) == word; }
  /// At the command `name` (with its backslash), not at a longer one that begins so (\rightarrow).
  bool atCommand(std::string_view name) const {
    const std::size_t end = i_ + name.size();
    return startsWith(name) && (end >= s_.size() || !std::isalpha(static_cast<unsigned char>(s_[end])));
  }
  /// At a row's end: }, &, \\, \right, \end or the end of the input.
  bool atRowEnd() {
    skipSpaces();
    return atEnd() || s_[i_] == '}' || s_[i_] == '&' || startsWith("\\\\") || atCommand("\\right") ||
           atCommand("\\end");
  }

  Node readRow(int depth) {
    if (depth > kMaxMathDepth) fail("groups nested deeper than " + std::to_string(kMaxMathDepth));
    Node row;
    while (!atRowEnd()) row.children.push_back(readScripts(depth));
    return row;
  }

  /// An atom and its _ and ^ (either order, each at most once).
  Node readScripts(int depth) {
    Node base = readAtom(depth);
    Node sub, sup;
    bool has_sub = false, has_sup = false;
    for (skipSpaces(); !atEnd() && (s_[i_] == '_' || s_[i_] == '^'); skipSpaces()) {
      const bool is_sub = s_[i_] == '_';
      bool& has = is_sub ? has_sub : has_sup;
      if (has) fail(is_sub ? "a second subscript" : "a second superscript");
      has = true;
      ++i_;
      skipSpaces();
      if (atEnd() || atRowEnd()) fail(is_sub ? "_ without a subscript" : "^ without a superscript");
      (is_sub ? sub : sup) = readAtom(depth + 1);
    }
    if (!has_sub && !has_sup) return base;
    Node scripts;
    scripts.kind = NodeKind::Scripts;
    scripts.children = {std::move(base), std::move(sub), std::move(sup)};
    return scripts;
  }

  Node readGroup(int depth) {
    skipSpaces();
    if (atEnd() || s_[i_] != '{') fail("expected '{'");
    ++i_;
    Node row = readRow(depth + 1);
    if (atEnd() || s_[i_] != '}') fail("expected '}'");
    ++i_;
    return row;
  }

  /// A brace group's text (for \text, \mathrm, \operatorname, \begin's name), with the escaped
  /// signs \_ \{ \} \& \% \# \$ and \  as the signs themselves (a URDF joint's name:
  /// \mathrm{shoulder\_pan\_joint}).
  std::string readRawGroup() {
    skipSpaces();
    if (atEnd() || s_[i_] != '{') fail("expected '{'");
    ++i_;
    std::string text;
    while (!atEnd() && s_[i_] != '}') {
      if (s_[i_] == '{') fail("a brace inside plain text");
      if (s_[i_] == '\\') {
        if (i_ + 1 >= s_.size() || std::string_view("_{}&%#$ ").find(s_[i_ + 1]) == std::string_view::npos)
          fail("a command inside plain text (only \\_ \\{ \\} \\& \\% \\# \\$ are)");
        ++i_;
      }
      text += s_[i_++];
    }
    if (atEnd()) fail("expected '}'");
    ++i_;
    return text;
  }

  Node readAtom(int depth) {
    if (depth > kMaxMathDepth) fail("groups nested deeper than " + std::to_string(kMaxMathDepth));
    skipSpaces();
    if (atEnd()) fail("the formula ends where an atom was expected");
    const char c = s_[i_];
    if (c == '{') return readGroup(depth);
    if (c == '\\') return readCommand(depth);
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return readNumber();
    ++i_;
    if (std::isalpha(static_cast<unsigned char>(c))) return leaf(NodeKind::Symbol, std::string(1, c));
    switch (c) {
      case '+': return leaf(NodeKind::Operator, "+");
      case '-': return leaf(NodeKind::Operator, "−");
      case '=': return leaf(NodeKind::Operator, "=");
      case '<': return leaf(NodeKind::Operator, "<");
      case '>': return leaf(NodeKind::Operator, ">");
      case '*': return leaf(NodeKind::Operator, "∗");
      case '/': return leaf(NodeKind::Symbol, "/");
      case '|': return leaf(NodeKind::Symbol, "|");
      case '\'': return leaf(NodeKind::Symbol, "′");
      case ',':
      case ';':
      case ':':
      case '!':
      case '?': return leaf(NodeKind::Punct, std::string(1, c));
      case '(':
      case '[': return leaf(NodeKind::Open, std::string(1, c));
      case ')':
      case ']': return leaf(NodeKind::Close, std::string(1, c));
      default: break;
    }
    --i_;
    if (static_cast<unsigned char>(c) >= 0x80) return readUtf8Symbol();
    fail(std::string("unexpected '") + c + "'");
  }

  Node readNumber() {
    const std::size_t start = i_;
    while (!atEnd() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.')) ++i_;
    return leaf(NodeKind::Number, std::string(s_.substr(start, i_ - start)));
  }

  /// A character written directly in UTF-8 (θ rather than \theta): a symbol.
  Node readUtf8Symbol() {
    const std::size_t start = i_++;
    while (!atEnd() && (static_cast<unsigned char>(s_[i_]) & 0xC0) == 0x80) ++i_;
    return leaf(NodeKind::Symbol, std::string(s_.substr(start, i_ - start)));
  }

  std::string readCommandName() {
    const std::size_t start = ++i_;  // past the backslash
    if (atEnd()) fail("a backslash at the end");
    if (!std::isalpha(static_cast<unsigned char>(s_[i_]))) return std::string(1, s_[i_++]);
    while (!atEnd() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
    return std::string(s_.substr(start, i_ - start));
  }

  Node readCommand(int depth) {
    const std::size_t at = i_;
    const std::string name = readCommandName();
    if (const std::optional<MathCommand> command = mathCommand(name)) {
      Node n = leaf(command->kind, std::string(command->text));
      n.width_em = command->width_em;
      return n;
    }
    if (name == "frac") {
      Node n;
      n.kind = NodeKind::Fraction;
      n.children.push_back(readGroup(depth));
      n.children.push_back(readGroup(depth));
      return n;
    }
    if (name == "sqrt" || name == "dot") {
      Node n;
      n.kind = name == "sqrt" ? NodeKind::Root : NodeKind::Accent;
      n.children.push_back(readAtom(depth + 1));
      return n;
    }
    if (name == "text" || name == "mathrm") return leaf(NodeKind::Text, readRawGroup());
    if (name == "operatorname") return leaf(NodeKind::Function, readRawGroup());
    if (name == "left") return readFenced(depth);
    if (name == "begin") return readEnvironment(depth);
    i_ = at;
    fail("unknown command \\" + name + " (the typesetter reads " + std::string(kKnown) + ")");
  }

  /// The delimiter after \left or \right: ( ) [ ] | or . for none.
  std::string readDelimiter() {
    skipSpaces();
    if (atEnd()) fail("a delimiter expected after \\left or \\right");
    const char c = s_[i_];
    if (c == '(' || c == ')' || c == '[' || c == ']' || c == '|' || c == '.') {
      ++i_;
      return std::string(1, c);
    }
    fail(std::string("'") + c + "' is not a delimiter the typesetter draws: ( ) [ ] | or .");
  }

  Node readFenced(int depth) {
    Node n;
    n.kind = NodeKind::Fenced;
    n.text = readDelimiter();
    n.children.push_back(readRow(depth + 1));
    if (!atCommand("\\right")) fail("\\left without \\right");
    i_ += 6;
    n.text += readDelimiter();
    return n;
  }

  Node readEnvironment(int depth) {
    const std::size_t begin = i_ - 6;  // at \begin
    const std::string name = readRawGroup();
    Node n;
    if (name == "bmatrix" || name == "pmatrix" || name == "matrix") {
      n.kind = NodeKind::Matrix;
      n.text = name == "bmatrix" ? "[]" : name == "pmatrix" ? "()" : "";
    } else if (name == "aligned") {
      n.kind = NodeKind::Aligned;
    } else {
      failAt(begin, "unknown environment " + name + " (bmatrix, pmatrix, matrix and aligned are read)");
    }
    n.cells.emplace_back();
    std::size_t cells = 0;
    while (true) {
      n.cells.back().push_back(readRow(depth + 1));
      if (atEnd()) fail("\\begin{" + name + "} without \\end{" + name + "}");
      if (++cells > kMaxMatrixCells) fail("a matrix of more than " + std::to_string(kMaxMatrixCells) + " cells");
      if (s_[i_] == '&') {
        ++i_;
      } else if (startsWith("\\\\")) {
        i_ += 2;
        n.cells.emplace_back();
      } else if (atCommand("\\end")) {
        const std::size_t end = i_;
        i_ += 4;
        if (readRawGroup() != name) failAt(end, "\\begin{" + name + "} closed by another \\end");
        if (n.cells.size() > 1 && n.cells.back().size() == 1 && n.cells.back().front().empty())
          n.cells.pop_back();  // a \\ before \end ends the last row; it starts none
        return n;
      } else {
        fail(std::string("unexpected '") + s_[i_] + "' in " + name);
      }
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

}  // namespace

Node readMath(std::string_view latex) {
  if (latex.size() > kMaxMathBytes)
    throw MathSyntaxError("a formula of " + std::to_string(latex.size()) + " bytes (at most " +
                          std::to_string(kMaxMathBytes) + " are typeset)");
  return Reader(latex).document();
}

}  // namespace kinelab::typeset
