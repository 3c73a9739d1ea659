// A derivation as LaTeX: amsmath bmatrix fragments for KaTeX and Jupyter, or a whole document.
#include "derivation_writer.hpp"

namespace kinelab {
namespace {

using symbolic::Notation;

/// "z3" as z_{3}.
std::string subscripted(const std::string& label) { return label.substr(0, 1) + "_{" + label.substr(1) + "}"; }

std::string latexMatrix(const std::vector<std::vector<std::string>>& rows) {
  std::string out = "\\begin{bmatrix}";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) out += (c ? " & " : " ") + rows[r][c];
    out += r + 1 < rows.size() ? " \\\\\n" : " ";
  }
  return out + "\\end{bmatrix}";
}

/// "T = [matrix]", and when an entry would run past 60 characters the sums its entries repeat named
/// u_1, u_2, ... in the matrix and defined in a second fragment.
void addMatrix(std::vector<std::string>& fragments, const std::string& title, const Polynomials& matrix,
               const symbolic::SymbolNames& names) {
  std::vector<symbolic::Polynomial> entries;
  bool long_entry = false;
  for (const auto& row : matrix)
    for (const symbolic::Polynomial& p : row) {
      entries.push_back(p);
      long_entry = long_entry || symbolic::text(p, names).size() > 60;
    }
  const symbolic::NamedText named =
      symbolic::textWithNamedSums(entries, names, Notation::Latex, long_entry ? 24 : static_cast<std::size_t>(-1));
  Strings rows;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (k % matrix.front().size() == 0) rows.emplace_back();
    rows.back().push_back(named.entries[k]);
  }
  fragments.push_back(title + " = " + latexMatrix(rows));
  if (named.definitions.empty()) return;
  std::string where = "\\begin{aligned}";
  for (std::size_t k = 0; k < named.definitions.size(); ++k)
    where += (k ? " \\\\\n" : " ") + symbolic::latexSymbol(named.definitions[k].first) +
             " &= " + named.definitions[k].second;
  fragments.push_back(where + " \\end{aligned}");
}

std::vector<std::string> jacobianFragments(const symbolic::Derivation& d, const Writer& w) {
  std::vector<std::string> fragments;
  for (std::size_t j = 0; j < d.jacobian.columns.size(); ++j) {
    const symbolic::JacobianColumn& c = d.jacobian.columns[j];
    const auto [z, o] = axisLabels(d, static_cast<int>(j));
    const bool revolute = d.robot.joints()[j].isRevolute();
    const std::string linear = revolute ? subscripted(z) + " \\times (p - " + subscripted(o) + ")" : subscripted(z);
    fragments.push_back("J_{" + std::to_string(j + 1) + "} = \\begin{bmatrix} " + linear + " \\\\ " +
                        (revolute ? subscripted(z) : "0") + " \\end{bmatrix} = " +
                        latexMatrix({{w(c.linear[0])},
                                     {w(c.linear[1])},
                                     {w(c.linear[2])},
                                     {w(c.angular[0])},
                                     {w(c.angular[1])},
                                     {w(c.angular[2])}}));
  }
  addMatrix(fragments, "J", shown(d.jacobian), d.fk.names);
  if (!d.determinant.rows.empty()) fragments.push_back("\\det J = " + w(d.determinant.value));
  return fragments;
}

std::vector<std::string> analyticalFragments(const symbolic::Derivation& d) {
  std::vector<std::string> fragments;
  for (const auto* A : {&*d.zyz, &*d.rpy}) {
    if (A->undefined_everywhere) {  // said, not dropped: the seed SCARA's ZYZ (ERRATA 8)
      fragments.push_back(std::string("J_{A,\\mathrm{") + (A->convention == EulerConvention::Zyz ? "ZYZ" : "RPY") +
                          "}}: \\text{" + A->singular + "}");
      continue;
    }
    const auto angles = symbolic::eulerAngleNames(A->convention);
    std::string rates;
    for (const char* angle : angles)
      rates += (rates.empty() ? "" : " \\\\ ") + std::string("\\dot{") + symbolic::latexSymbol(angle) + "}";
    fragments.push_back("\\begin{bmatrix} " + rates +
                        " \\end{bmatrix} = " + latexMatrix(analyticalRates(*A, Notation::Latex)) + " \\dot{q}");
  }
  return fragments;
}

std::vector<std::string> ikFragments(const symbolic::IkFormulas& ik, const std::vector<std::string>& joints) {
  std::vector<std::string> fragments;
  for (const auto& [name, f] : ik.named) fragments.push_back(symbolic::latexSymbol(name) + " = " + f.latex);
  for (const symbolic::IkBranchFormulas& b : ik.branches) {
    std::string lines = "\\begin{aligned} " + symbolic::latexSymbol(b.sine.first) + " &= " + b.sine.second.latex;
    for (std::size_t j = 0; j < b.steps.size(); ++j)
      lines += " \\\\\n" + symbolic::latexSymbol(joints[j]) + " &= " + b.steps[j].latex;
    fragments.push_back(lines + " \\end{aligned}");
  }
  return fragments;
}

}  // namespace

void printDerivationLatex(std::ostream& out, const DerivationParts& parts, const symbolic::Derivation& d,
                          bool standalone) {
  Writer w{d.fk.names, Notation::Latex};
  std::vector<std::string> fragments;
  if (parts.frames)
    for (std::size_t j = 0; j < d.fk.joint.size(); ++j) {
      const std::string i = std::to_string(j + 1);
      addMatrix(fragments, "A_{" + i + "}", shown(d.fk.joint[j]), d.fk.names);
      addMatrix(fragments, "T_{0}^{" + i + "}", shown(d.fk.cumulative[j]), d.fk.names);
    }
  addMatrix(fragments, "T", shown(d.fk.tool), d.fk.names);
  if (parts.jacobian)
    for (std::string& f : jacobianFragments(d, w)) fragments.push_back(std::move(f));
  if (parts.analytical)
    for (std::string& f : analyticalFragments(d)) fragments.push_back(std::move(f));
  if (parts.ik)
    for (std::string& f : ikFragments(*d.ik, d.fk.names.joints)) fragments.push_back(std::move(f));
  if (standalone) out << "\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n\\small\n";
  for (std::size_t f = 0; f < fragments.size(); ++f)
    out << (f ? "\n" : "") << (standalone ? "\\[\n" + fragments[f] + "\n\\]\n" : fragments[f] + "\n");
  if (standalone) out << "\\end{document}\n";
}

}  // namespace kinelab
