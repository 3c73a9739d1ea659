// `kinelab derive`: the derivation written as text, LaTeX fragments or JSON.
#include "derive_command.hpp"

#include <algorithm>
#include <sstream>

#include "derivation_writer.hpp"
#include "robot_argument.hpp"

namespace kinelab {
namespace {

/// `kinelab help derive`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kDeriveHelp =
    R"(kinelab derive ROBOT [--what fk|frames|jacobian|analytical|ik|all] [--keep NAMES|all] [--as dh|ets|screws]
               [--dh standard|modified] [--format text|latex|json] [--abbreviate] [--standalone]
  The robot's kinematics multiplied out symbolically in its joint variables: the tool pose (fk),
  each joint's A_i and T_0^i (frames), the geometric Jacobian column by column, z_{i-1} x (p - p_{i-1})
  over z_{i-1}, with the determinant of its square task block and where that vanishes (jacobian),
  the analytical Jacobians for ZYZ and roll-pitch-yaw, their rate rows adj(T) J_w / det T in the
  Euler angles as symbols, and where they are undefined (analytical), the closed-form IK as
  formulas in the target with the robot's numbers (ik: SCARA-shaped arms, eq. 1.26 with atan2 and
  both elbows; six-joint arms with a spherical wrist, the wrist centre and then Paden-Kahan
  subproblems 3, 2, 2 and 1, in the target's position px py pz and rotation r11 ... r33; each
  branch a choice of the signs sigma), or all of them, in the robot's own description: its D-H
  table's rows, its elementary transforms (a URDF's: its origins, as numbers) or the exponentials
  of its screws.
  --as    another description: dh (a robot without a table gets the one `kinelab convert` derives
          by common normals, its free choices named; --dh picks the convention), ets or screws.
  --keep  parameters kept as symbols, comma-separated, or all: D-H a1,a2 or alpha2,theta4
          (standard tables number a and alpha with their row, modified ones with the row before);
          elementary transforms e1,e3 by position; screws have none.
          The others are the robot's numbers; angles within 1e-9 rad of a multiple of 90 deg fold
          to exact 0 and +-1.
  --format text (the default), latex (amsmath bmatrix fragments, one per blank-line-separated
          block, for KaTeX and Jupyter; --standalone makes a whole document) or json (every entry a
          string SymPy's sympify reads: variables, parameters, T, frames, jacobian, determinant,
          analytical, ik and its targets; each IK branch has "steps", [name, value] pairs that,
          evaluated in order from the targets, give its joints, and "q", each joint's value: in
          the targets alone when ik_q_in_targets is true, else in the names of the steps).
  --abbreviate  c12 and s12 for cos(q1+q2) and sin(q1+q2) (text and latex).
  --tip LINK  a URDF ROBOT's chain ends at LINK;  --package-path DIR[:DIR]  where to find its package:// meshes.
  Example: kinelab derive seed-scara --what jacobian --keep a1,a2
)";

bool wants(const DeriveRequest& r, DeriveWhat part) { return r.what == part || r.what == DeriveWhat::All; }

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
  r.keep.analytical = wants(r, DeriveWhat::Analytical);
  r.keep.ik = wants(r, DeriveWhat::Ik);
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
    } catch (const symbolic::KeepError& e) {
      throw UsageError(std::string("--keep: ") + e.what());
    }
  }();
  d.fk.names.abbreviate = r.abbreviate;
  const DerivationParts parts{wants(r, DeriveWhat::Frames), wants(r, DeriveWhat::Jacobian),
                              wants(r, DeriveWhat::Analytical), wants(r, DeriveWhat::Ik)};
  if (r.format == DeriveFormat::Json)
    out << jsonText(derivationJson(parts, d)) << '\n';
  else if (r.format == DeriveFormat::Latex)
    printDerivationLatex(out, parts, d, r.standalone);
  else
    printDerivationText(out, parts, d);
  return 0;
}

const char* deriveCommandHelp(const std::string& command) { return command == "derive" ? kDeriveHelp : nullptr; }

}  // namespace kinelab
