// `kinelab derive`: the derivation written as text, LaTeX fragments or JSON.
#include "derive_command.hpp"

#include <algorithm>
#include <sstream>

#include "json_values.hpp"
#include "robot_argument.hpp"
#include "text_report.hpp"

namespace kinelab {
namespace {

using symbolic::Notation;
using symbolic::Polynomial;

/// `kinelab help derive`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kDeriveHelp =
    R"(kinelab derive ROBOT [--what fk|frames|jacobian|all] [--keep NAMES|all] [--as dh|ets|screws]
               [--dh standard|modified] [--format text|latex|json] [--abbreviate] [--standalone]
  The robot's kinematics multiplied out symbolically in its joint variables: the tool pose (fk),
  each joint's A_i and T_0^i (frames), the geometric Jacobian column by column, z_{i-1} x (p - p_{i-1})
  over z_{i-1}, with the determinant of its square task block and where that vanishes (jacobian),
  or all of them, in the robot's own description: its D-H table's rows, its elementary transforms
  (a URDF's: its origins, as numbers) or the exponentials of its screws.
  --as    another description: dh (a robot without a table gets the one `kinelab convert` derives
          by common normals, its free choices named; --dh picks the convention), ets or screws.
  --keep  parameters kept as symbols, comma-separated, or all: D-H a1,a2 or alpha2,theta4
          (standard tables number a and alpha with their row, modified ones with the row before);
          elementary transforms e1,e3 by position; screws have none.
          The others are the robot's numbers; angles within 1e-9 rad of a multiple of 90 deg fold
          to exact 0 and +-1.
  --format text (the default), latex (amsmath bmatrix fragments, one per blank-line-separated
          block, for KaTeX and Jupyter; --standalone makes a whole document) or json (every entry a
          string SymPy's sympify reads: variables, parameters, T, frames, jacobian, determinant).
  --abbreviate  c12 and s12 for cos(q1+q2) and sin(q1+q2) (text and latex).
  --tip LINK  a URDF ROBOT's chain ends at LINK;  --package-path DIR[:DIR]  where to find its package:// meshes.
  Example: kinelab derive seed-scara --what jacobian --keep a1,a2
)";

bool wants(const DeriveRequest& r, DeriveWhat part) { return r.what == part || r.what == DeriveWhat::All; }

/// The derivation's expressions as strings in one notation, angle sums written as such.
struct Writer {
  const symbolic::SymbolNames& names;
  Notation notation;
  std::string operator()(const Polynomial& p) const { return symbolic::text(p.withAngleSums(), names, notation); }
  std::vector<std::vector<std::string>> transform(const symbolic::Transform& T) const {
    std::vector<std::vector<std::string>> rows;
    for (const auto& row : T.m) {
      rows.emplace_back();
      for (const Polynomial& p : row) rows.back().push_back((*this)(p));
    }
    return rows;
  }
  std::string row(const symbolic::Vector3& v) const {
    return "[" + (*this)(v[0]) + ", " + (*this)(v[1]) + ", " + (*this)(v[2]) + "]";
  }
  std::vector<std::vector<std::string>> jacobian(const symbolic::SymbolicJacobian& J) const {
    std::vector<std::vector<std::string>> rows(6);
    for (int r = 0; r < 6; ++r)
      for (std::size_t c = 0; c < J.columns.size(); ++c)
        rows[static_cast<std::size_t>(r)].push_back((*this)(J.entry(r, static_cast<int>(c))));
    return rows;
  }
};

/// What joint j's column is written with: z_{j-1} and p_{j-1} of a standard table (z0 for the
/// first joint), z_j of a modified one; w_j and r_j (axis and point) for ETS and screws.
std::pair<std::string, std::string> axisLabels(const symbolic::Derivation& d, int j) {
  if (d.fk.description != DescriptionKind::DenavitHartenberg)
    return {"w" + std::to_string(j + 1), "r" + std::to_string(j + 1)};
  const std::string k = std::to_string(d.fk.convention == DhConvention::Standard ? j : j + 1);
  return {"z" + k, "p" + k};
}

/// "standard D-H table", "elementary transforms Rz(q1) tx(0.5) ...", "screws (product of exponentials)".
std::string descriptionText(const symbolic::Derivation& d) {
  switch (d.fk.description) {
    case DescriptionKind::DenavitHartenberg:
      return std::string(dhConventionName(d.fk.convention)) + " D-H table" +
             (d.derived_table ? ", derived by common normals" : "");
    case DescriptionKind::ElementaryTransforms: {
      std::string factors;
      for (const ElementaryTransform& f : d.robot.ets()) factors += " " + f.text(d.robot.jointNames());
      return "elementary transforms" + factors + " (e1, e2, ... by position)";
    }
    case DescriptionKind::Screws: return "screws (the product of exponentials e^[S1]q1 ... M)";
  }
  return "";
}

// ---- text -------------------------------------------------------------------------------------

void printTextMatrix(std::ostream& out, const std::string& title, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  std::size_t total = 0;
  for (const std::size_t w : widths) total += w + 2;
  out << title << '\n';
  if (total > 120) {  // too wide to align: one entry a line
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t c = 0; c < rows[r].size(); ++c)
        out << "  (" << r + 1 << ',' << c + 1 << ") " << rows[r][c] << '\n';
    return;
  }
  for (const auto& row : rows) {
    out << "  [";
    for (std::size_t c = 0; c < row.size(); ++c)
      out << (c ? "  " : " ") << row[c] << std::string(widths[c] - row[c].size(), ' ');
    out << " ]\n";
  }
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
  printTextMatrix(out, "J (base frame; rows vx vy vz wx wy wz) =", w.jacobian(d.jacobian));
}

std::string determinantRows(const symbolic::TaskDeterminant& det) {
  std::string rows;
  for (const int r : det.rows)
    rows += (rows.empty() ? "" : " ") + std::string(symbolic::kJacobianRowNames[static_cast<std::size_t>(r)]);
  return rows;
}

void printText(std::ostream& out, const DeriveRequest& r, const symbolic::Derivation& d) {
  Writer w{d.fk.names, Notation::Python};
  printTextHeader(out, d);
  if (wants(r, DeriveWhat::Frames))
    for (std::size_t j = 0; j < d.fk.joint.size(); ++j) {
      printTextMatrix(out, "A" + std::to_string(j + 1) + " =", w.transform(d.fk.joint[j]));
      printTextMatrix(out, "T_0^" + std::to_string(j + 1) + " =", w.transform(d.fk.cumulative[j]));
    }
  printTextMatrix(out, "T (tool pose) =", w.transform(d.fk.tool));
  if (!wants(r, DeriveWhat::Jacobian)) return;
  printTextJacobian(out, d, w);
  if (d.determinant.rows.empty())
    out << "det: none: " << d.determinant.why_none << '\n';
  else
    out << "det J[" << determinantRows(d.determinant) << "] = " << w(d.determinant.value) << "\n  singular where "
        << symbolic::singularSetText(d.determinant, d.fk.names) << '\n';
}

// ---- LaTeX ------------------------------------------------------------------------------------

std::string latexMatrix(const std::vector<std::vector<std::string>>& rows) {
  std::string out = "\\begin{bmatrix}";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) out += (c ? " & " : " ") + rows[r][c];
    out += r + 1 < rows.size() ? " \\\\\n" : " ";
  }
  return out + "\\end{bmatrix}";
}

void printLatex(std::ostream& out, const DeriveRequest& r, const symbolic::Derivation& d) {
  Writer w{d.fk.names, Notation::Latex};
  std::vector<std::string> fragments;
  if (wants(r, DeriveWhat::Frames))
    for (std::size_t j = 0; j < d.fk.joint.size(); ++j) {
      const std::string i = std::to_string(j + 1);
      fragments.push_back("A_{" + i + "} = " + latexMatrix(w.transform(d.fk.joint[j])));
      fragments.push_back("T_{0}^{" + i + "} = " + latexMatrix(w.transform(d.fk.cumulative[j])));
    }
  fragments.push_back("T = " + latexMatrix(w.transform(d.fk.tool)));
  if (wants(r, DeriveWhat::Jacobian)) {
    for (std::size_t j = 0; j < d.jacobian.columns.size(); ++j) {
      const symbolic::JacobianColumn& c = d.jacobian.columns[j];
      const auto [z, o] = axisLabels(d, static_cast<int>(j));
      const std::string zl = z.substr(0, 1) + "_{" + z.substr(1) + "}", ol = o.substr(0, 1) + "_{" + o.substr(1) + "}";
      const bool revolute = d.robot.joints()[j].isRevolute();
      const std::string linear = revolute ? zl + " \\times (p - " + ol + ")" : zl;
      fragments.push_back("J_{" + std::to_string(j + 1) + "} = \\begin{bmatrix} " + linear + " \\\\ " +
                          (revolute ? zl : "0") + " \\end{bmatrix} = " +
                          latexMatrix({{w(c.linear[0])},
                                       {w(c.linear[1])},
                                       {w(c.linear[2])},
                                       {w(c.angular[0])},
                                       {w(c.angular[1])},
                                       {w(c.angular[2])}}));
    }
    fragments.push_back("J = " + latexMatrix(w.jacobian(d.jacobian)));
    if (!d.determinant.rows.empty()) fragments.push_back("\\det J = " + w(d.determinant.value));
  }
  if (r.standalone) out << "\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n\\small\n";
  for (std::size_t f = 0; f < fragments.size(); ++f)
    out << (f ? "\n" : "") << (r.standalone ? "\\[\n" + fragments[f] + "\n\\]\n" : fragments[f] + "\n");
  if (r.standalone) out << "\\end{document}\n";
}

// ---- JSON -------------------------------------------------------------------------------------

Json stringMatrix(const std::vector<std::vector<std::string>>& rows) {
  Json out = Json::array();
  for (const auto& row : rows) out.push_back(row);
  return out;
}

Json toJson(const DeriveRequest& r, const symbolic::Derivation& d) {
  Writer w{d.fk.names, Notation::Python};
  const bool dh = d.fk.description == DescriptionKind::DenavitHartenberg;
  Json out{{"robot", d.robot.name()},
           {"description", descriptionKindName(d.fk.description)},
           {"convention", dh ? Json(dhConventionName(d.fk.convention)) : Json(nullptr)},
           {"derived_table", d.derived_table},
           {"choices", d.table_choices},
           {"variables", d.fk.names.joints}};
  Json parameters = Json::object();
  for (std::size_t k = 0; k < d.fk.names.parameters.size(); ++k)
    parameters[d.fk.names.parameters[k]] = d.fk.parameter_values[k];
  out["parameters"] = parameters;
  out["T"] = stringMatrix(w.transform(d.fk.tool));
  if (wants(r, DeriveWhat::Frames)) {
    out["frames"] = Json::array();
    for (std::size_t j = 0; j < d.fk.joint.size(); ++j)
      out["frames"].push_back(
          {{"A", stringMatrix(w.transform(d.fk.joint[j]))}, {"T", stringMatrix(w.transform(d.fk.cumulative[j]))}});
  }
  if (wants(r, DeriveWhat::Jacobian)) {
    out["jacobian"] = stringMatrix(w.jacobian(d.jacobian));
    Json det{{"rows", Json::array()},
             {"value", nullptr},
             {"singular", symbolic::singularSetText(d.determinant, d.fk.names)}};
    for (const int row : d.determinant.rows)
      det["rows"].push_back(symbolic::kJacobianRowNames[static_cast<std::size_t>(row)]);
    if (!d.determinant.rows.empty()) det["value"] = w(d.determinant.value);
    out["determinant"] = det;
  }
  return out;
}

std::vector<std::string> commaSeparated(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream split(text);
  for (std::string name; std::getline(split, name, ',');)
    if (!name.empty()) out.push_back(name);
  return out;
}

}  // namespace

DeriveRequest parseDeriveRequest(const CommandLine& line) {
  line.allowOnly(withUrdfOptions({"what", "keep", "as", "dh", "format", "abbreviate", "standalone"}));
  if (line.positional.size() != 1) throw UsageError("'derive' takes one ROBOT (a preset, a robot file or a URDF file)");
  DeriveRequest r(robotArgument(line));
  if (const auto what = choiceIfGiven(line, "what", kDeriveWhatNames)) r.what = *what;
  if (const auto format = choiceIfGiven(line, "format", kDeriveFormatNames)) r.format = *format;
  r.keep.description = choiceIfGiven(line, "as", kDescriptionKindNames);
  r.keep.convention = choiceIfGiven(line, "dh", kDhConventionNames);
  if (r.keep.convention && r.keep.description.value_or(r.robot.primary()) != DescriptionKind::DenavitHartenberg)
    throw UsageError("--dh chooses a D-H table's convention: it goes with a D-H robot or --as dh");
  if (line.options.count("keep")) {
    const std::string keep = line.textOption("keep");
    r.keep.keep_all = keep == "all";
    if (!r.keep.keep_all) r.keep.keep = commaSeparated(keep);
    if (!r.keep.keep_all && r.keep.keep.empty()) throw UsageError("--keep takes parameter names (a1,alpha2) or all");
  }
  r.keep.determinant = wants(r, DeriveWhat::Jacobian);
  r.abbreviate = line.flag("abbreviate");
  r.standalone = line.flag("standalone");
  if (r.abbreviate && r.format == DeriveFormat::Json)
    throw UsageError("--abbreviate is for reading (text, latex); JSON's entries stay SymPy expressions");
  if (r.standalone && r.format != DeriveFormat::Latex) throw UsageError("--standalone goes with --format latex");
  return r;
}

int runDerive(const CommandLine& line, std::ostream& out) {
  const DeriveRequest r = parseDeriveRequest(line);
  symbolic::Derivation d = [&] {
    try {
      return symbolic::derive(r.robot, r.keep);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--keep: ") + e.what());
    }
  }();
  d.fk.names.abbreviate = r.abbreviate;
  if (r.format == DeriveFormat::Json)
    out << jsonText(toJson(r, d)) << '\n';
  else if (r.format == DeriveFormat::Latex)
    printLatex(out, r, d);
  else
    printText(out, r, d);
  return 0;
}

const char* deriveCommandHelp(const std::string& command) { return command == "derive" ? kDeriveHelp : nullptr; }

}  // namespace kinelab
