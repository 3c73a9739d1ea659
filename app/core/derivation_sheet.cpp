// Deriving a sheet: the symbolic room's derivation, its steps as LaTeX, each read for the typesetter.
#include "derivation_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <chrono>

#include "cancel_scope.hpp"
#include "elapsed.hpp"
#include "math_reader.hpp"

namespace kinelab {

bool DerivationQuery::sameAs(const DerivationQuery& other) const {
  return document && other.document && document->stamps.robot == other.document->stamps.robot && keep == other.keep &&
         description == other.description && abbreviate == other.abbreviate;
}

namespace {

/// "q1 = shoulder_pan_joint, ...", where the derivation numbered the joints.
std::string jointLegend(const symbolic::Derivation& d) {
  if (!d.joints_numbered) return {};
  const std::vector<std::string> own = d.robot.jointNames();
  std::string legend;
  for (std::size_t j = 0; j < own.size(); ++j)
    legend += (legend.empty() ? "" : ", ") + d.fk.names.joints[j] + " = " + own[j];
  return legend;
}

symbolic::Derivation derivation(const DerivationQuery& query, std::string& problem) {
  symbolic::DerivationRequest request = symbolic::DerivationRequest{}.keeping(query.keep);
  request.analytical = request.ik = request.numbered_joints = true;
  request.description = query.description;
  // A kept name the robot no longer has (a row removed, the convention switched): said, and
  // derived without the kept names, so that the pane still offers the ones it has.
  symbolic::Derivation d = [&] {
    try {
      return symbolic::derive(query.document->robot, request);
    } catch (const symbolic::KeepError& e) {
      problem = std::string(e.what()) + "; shown with no parameter kept";
      return symbolic::derive(query.document->robot, request.keeping({}));
    }
  }();
  d.fk.names.abbreviate = query.abbreviate;
  return d;
}

/// A number as the substituted matrices show it: four decimals, a whole number (0, 1, -1) without
/// them, never "-0.0000".
std::string decimal(double value) {
  if (std::abs(value - std::round(value)) < 5e-5) return std::to_string(static_cast<long>(std::round(value)));
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value);
  return text;
}

std::string numericMatrix(const Eigen::MatrixXd& m) {
  std::string out = "\\begin{bmatrix}";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out += (c ? " & " : " ") + decimal(m(r, c));
    out += r + 1 < m.rows() ? " \\\\\n" : " ";
  }
  return out + "\\end{bmatrix}";
}

Eigen::MatrixXd jacobianAt(const symbolic::SymbolicJacobian& J, const std::vector<double>& q,
                           const std::vector<double>& parameters, int only_column) {
  const int first = only_column < 0 ? 0 : only_column;
  const int last = only_column < 0 ? static_cast<int>(J.columns.size()) : only_column + 1;
  Eigen::MatrixXd m(6, last - first);
  for (int c = first; c < last; ++c)
    for (int r = 0; r < 6; ++r) m(r, c - first) = J.entry(r, c).evaluate(q, parameters);
  return m;
}

}  // namespace

std::optional<int> jointOfSymbol(const DerivationSheet& sheet, const std::string& symbol, const std::string& subscript,
                                 const std::string& superscript) {
  const int dof = static_cast<int>(sheet.joint_names.size());
  const auto joint = [dof](long k) -> std::optional<int> {
    if (k < 0 || k >= dof) return std::nullopt;
    return static_cast<int>(k);
  };
  const std::string latin = symbol == "θ" ? "theta" : symbol == "α" ? "alpha" : symbol;
  const std::string name = latin + subscript;
  for (int j = 0; j < dof; ++j)
    if (sheet.joint_names[static_cast<std::size_t>(j)] == name) return j;
  if (sheet.description == DescriptionKind::DenavitHartenberg)  // four parameters a row, in row order
    for (std::size_t k = 0; k < sheet.parameters.size(); ++k)
      if (sheet.parameters[k].name == name) return joint(static_cast<long>(k / 4));
  if (subscript.empty() || subscript.size() > 2 || subscript.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  const long index = std::stol(subscript);
  if (latin == "T" && subscript == "0" && !superscript.empty() &&
      superscript.find_first_not_of("0123456789") == std::string::npos && superscript.size() <= 2)
    return joint(std::stol(superscript) - 1);
  if (!superscript.empty()) return std::nullopt;
  if (latin == "A" || latin == "J" || latin == "w" || latin == "r") return joint(index - 1);
  if (latin == "z" || latin == "p") {
    const bool standard = sheet.derivation && sheet.derivation->fk.convention == DhConvention::Standard;
    return joint(standard ? index : index - 1);
  }
  if ((latin == "c" || latin == "s") && subscript.size() == 1 && sheet.query.abbreviate) return joint(index - 1);
  return std::nullopt;
}

std::optional<std::string> substitutedLatex(const DerivationSheet& sheet, std::size_t step, const Eigen::VectorXd& q) {
  if (!sheet.derivation || step >= sheet.steps.size()) return std::nullopt;
  const symbolic::Derivation& d = *sheet.derivation;
  if (q.size() != d.robot.dof())
    throw std::invalid_argument("substitutedLatex: q has " + std::to_string(q.size()) + " values for " +
                                std::to_string(d.robot.dof()) + " joints");
  const std::vector<double> values(q.data(), q.data() + q.size());
  const std::vector<double>& parameters = d.fk.parameter_values;
  const DerivationStep& s = sheet.steps[step];
  const std::string i = std::to_string(s.joint + 1);
  switch (s.kind) {
    case StepKind::JointTransform:
      return "A_{" + i + "}(q) = " + numericMatrix(d.fk.joint[s.joint].evaluate(values, parameters));
    case StepKind::Cumulative:
      return "T_{0}^{" + i + "}(q) = " + numericMatrix(d.fk.cumulative[s.joint].evaluate(values, parameters));
    case StepKind::Tool: return "T(q) = " + numericMatrix(d.fk.tool.evaluate(values, parameters));
    case StepKind::JacobianColumn:
      return "J_{" + i + "}(q) = " + numericMatrix(jacobianAt(d.jacobian, values, parameters, s.joint));
    case StepKind::Jacobian: return "J(q) = " + numericMatrix(jacobianAt(d.jacobian, values, parameters, -1));
    case StepKind::Determinant: return "\\det J(q) = " + decimal(d.determinant.value.evaluate(values, parameters));
    default: return std::nullopt;
  }
}

DerivationSheet deriveSheet(const DerivationQuery& query, const CancelFlag* cancel) {
  const symbolic::CancelScope scope(cancel);
  const auto start = std::chrono::steady_clock::now();
  DerivationSheet sheet;
  sheet.query = query;
  try {
    auto shared = std::make_shared<const symbolic::Derivation>(derivation(query, sheet.problem));
    const symbolic::Derivation& d = *shared;
    sheet.joint_legend = jointLegend(d);
    sheet.derivation = shared;
    sheet.description = d.fk.description;
    sheet.joint_names = d.fk.names.joints;
    for (const std::string& name : symbolic::parameterNames(d.robot, d.fk.description))
      sheet.parameters.push_back({name, std::find(query.keep.begin(), query.keep.end(), name) != query.keep.end()});
    sheet.steps = derivationSteps(DerivationParts{true, true, true, true}, d);
    for (DerivationStep& step : sheet.steps) {
      try {
        sheet.formulas.push_back(typeset::readMath(step.latex));
      } catch (const typeset::MathSyntaxError& e) {  // a formula too long to typeset, say
        sheet.formulas.emplace_back();
        step.note = std::string("not typeset: ") + e.what() + (step.note.empty() ? "" : "; " + step.note);
      }
    }
    if (!d.not_kept.empty() && sheet.problem.empty()) sheet.problem = "not kept: " + d.not_kept.front();
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {  // KeepError, std::length_error, a D-H request without a table
    sheet.problem = e.what();
  }
  sheet.compute_ms = millisecondsSince(start);
  return sheet;
}

}  // namespace kinelab
