// A derivation as text: the pose, the frames, the Jacobian column by column, the analytical
// Jacobians, in SymPy's syntax (the text the page and the panel show).
#include <algorithm>

#include "derivation_writer.hpp"
#include "number_range.hpp"

namespace kinelab {
namespace {

using symbolic::Notation;

/// Column widths for aligned rows, or 0 when the rows are too wide to align (120 characters).
std::vector<std::size_t> alignedWidths(const Strings& rows) {
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  std::size_t total = 0;
  for (const std::size_t w : widths) total += w + 2;
  return total > 120 ? std::vector<std::size_t>{} : widths;
}

/// Rows of text, aligned in brackets (or one entry a line when too wide).
void printTextRows(std::ostream& out, const std::string& title, const Strings& rows) {
  out << title << '\n';
  const std::vector<std::size_t> widths = alignedWidths(rows);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (widths.empty()) {
      for (std::size_t c = 0; c < rows[r].size(); ++c)
        out << "  (" << r + 1 << ',' << c + 1 << ") " << rows[r][c] << '\n';
      continue;
    }
    out << "  [";
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      out << (c ? "  " : " ") << rows[r][c] << std::string(widths[c] - rows[r][c].size(), ' ');
    out << " ]\n";
  }
}

/// The matrix under its title, aligned in brackets; when too wide, one entry a line, with the
/// sums repeated among the entries named u1, u2, ... and defined after them.
void printTextMatrix(std::ostream& out, const std::string& title, const Polynomials& matrix,
                     const symbolic::SymbolNames& names) {
  const Strings rows = Writer{names, Notation::Python}.strings(matrix);
  if (!alignedWidths(rows).empty()) {
    printTextRows(out, title, rows);
    return;
  }
  out << title << '\n';
  std::vector<symbolic::Polynomial> entries;
  for (const auto& row : matrix) entries.insert(entries.end(), row.begin(), row.end());
  const symbolic::NamedText named = symbolic::textWithNamedSums(entries, names);
  const std::size_t columns = matrix.front().size();
  for (std::size_t k = 0; k < entries.size(); ++k)
    out << "  (" << k / columns + 1 << ',' << k % columns + 1 << ") " << named.entries[k] << '\n';
  for (const auto& [name, definition] : named.definitions) out << "  where " << name << " = " << definition << '\n';
}

void printTextHeader(std::ostream& out, const symbolic::Derivation& d) {
  out << d.robot.name() << ": " << descriptionText(d) << "; joint variables";
  for (std::size_t j = 0; j < d.fk.names.joints.size(); ++j)
    out << (j ? ", " : " ") << d.fk.names.joints[j] << (d.robot.joints()[j].isRevolute() ? " (rad)" : " (m)");
  out << '\n';
  for (const std::string& choice : d.table_choices) out << "  choice: " << choice << '\n';
  if (d.fk.names.parameters.empty())
    out << "Parameters: the robot's numbers (--keep NAMES or all keeps them as symbols)\n";
  for (std::size_t k = 0; k < d.fk.names.parameters.size(); ++k)
    out << (k ? ", " : "Kept parameters: ") << d.fk.names.parameters[k] << " = "
        << numberText(d.fk.parameter_values[k]);
  if (!d.fk.names.parameters.empty()) out << " (m and rad)\n";
  for (const std::string& note : d.not_kept) out << "  not kept: " << note << '\n';
}

void printTextJacobian(std::ostream& out, const symbolic::Derivation& d, const Writer& w) {
  for (std::size_t j = 0; j < d.jacobian.columns.size(); ++j) {
    const symbolic::JacobianColumn& c = d.jacobian.columns[j];
    const auto [z, o] = axisLabels(d, static_cast<int>(j));
    const bool revolute = d.robot.joints()[j].isRevolute();
    const std::string over = revolute ? z + " x (p - " + o + ") over " + z : z + " over 0";
    out << "Column " << j + 1 << ", " << d.fk.names.joints[j] << (revolute ? " (revolute): " : " (prismatic): ") << over
        << ", with " << z << " = " << w.row(c.axis);
    if (revolute) out << ", " << o << " = " << w.row(c.origin);
    out << "\n  [vx vy vz] = " << w.row(c.linear) << "\n  [wx wy wz] = " << w.row(c.angular) << '\n';
  }
  printTextMatrix(out, "J (base frame; rows vx vy vz wx wy wz) =", shown(d.jacobian), d.fk.names);
}

void printTextAnalytical(std::ostream& out, const symbolic::SymbolicAnalyticalJacobian& A) {
  const bool zyz = A.convention == EulerConvention::Zyz;
  const auto angles = symbolic::eulerAngleNames(A.convention);
  out << "Analytical Jacobian, " << (zyz ? "ZYZ" : "roll-pitch-yaw") << " (" << angles[0] << ", " << angles[1] << ", "
      << angles[2] << "): J_A = [J_v; T^-1 J_w], det T = " << symbolic::text(A.determinant, A.names) << '\n';
  out << "  " << A.singular << '\n';
  if (A.undefined_everywhere) return;
  printTextRows(out, std::string("  rows ") + angles[0] + "' " + angles[1] + "' " + angles[2] + "' =",
                analyticalRates(A, Notation::Python));
}

/// "sigma = -1", "sigma_e = -1, sigma_s = 1, sigma_w = 1".
std::string signsText(const symbolic::IkBranchFormulas& b) {
  std::string text;
  for (const symbolic::IkDefinition& d : b.signs) text += (text.empty() ? "" : ", ") + d.name + " = " + d.value.python;
  return text;
}

void printTextIk(std::ostream& out, const symbolic::IkFormulas& ik) {
  if (ik.solver.empty()) {
    out << "Inverse kinematics: " << ik.why_none << '\n';
    return;
  }
  out << "Inverse kinematics, " << ik.solver << "; target";
  for (const symbolic::Formula& t : ik.targets) out << ' ' << t.python;
  out << '\n';
  for (const symbolic::IkStage& stage : ik.stages) {
    out << "  " << stage.title << ":\n";
    for (const symbolic::IkDefinition& d : stage.definitions)
      out << "    " << d.name << " = " << d.value.python << '\n';
    if (!stage.note.empty()) out << "    (" << stage.note << ")\n";
  }
  out << "  branches:\n";
  for (const symbolic::IkBranchFormulas& b : ik.branches) out << "    " << b.name << ": " << signsText(b) << '\n';
}

}  // namespace

void printDerivationText(std::ostream& out, const DerivationParts& parts, const symbolic::Derivation& d) {
  Writer w{d.fk.names, Notation::Python};
  printTextHeader(out, d);
  if (parts.frames)
    for (std::size_t j = 0; j < d.fk.joint.size(); ++j) {
      printTextMatrix(out, "A" + std::to_string(j + 1) + " =", shown(d.fk.joint[j]), d.fk.names);
      printTextMatrix(out, "T_0^" + std::to_string(j + 1) + " =", shown(d.fk.cumulative[j]), d.fk.names);
    }
  printTextMatrix(out, "T (tool pose) =", shown(d.fk.tool), d.fk.names);
  if (parts.jacobian) {
    printTextJacobian(out, d, w);
    if (d.determinant.rows.empty())
      out << "det: none: " << d.determinant.why_none << '\n';
    else
      out << "det J[" << determinantRows(d.determinant) << "] = " << w(d.determinant.value) << "\n  singular where "
          << symbolic::singularSetText(d.determinant, d.fk.names) << '\n';
  }
  if (parts.analytical)
    for (const auto* A : {&*d.zyz, &*d.rpy}) printTextAnalytical(out, *A);
  if (parts.ik) printTextIk(out, *d.ik);
}

}  // namespace kinelab
