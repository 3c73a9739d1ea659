// Converting a robot between descriptions and file formats.
#include "convert_command.hpp"

#include "description_conversion.hpp"
#include "fk_comparison.hpp"
#include "robot_argument.hpp"
#include "robot_file.hpp"
#include "robot_file_writer.hpp"
#include "robot_library.hpp"
#include "urdf_file_writer.hpp"

namespace kinelab {
namespace {

std::string differenceText(const FkDifference& d) {
  return numberText(d.position) + " m and " + numberText(d.rotation) + " rad over " + std::to_string(d.samples) +
         " random configurations";
}

std::string descriptionText(const ConvertRequest& r) {
  if (r.urdf) return "URDF";
  if (r.kind != DescriptionKind::DenavitHartenberg)
    return r.kind == DescriptionKind::Screws ? "screw axes" : "elementary transforms";
  return std::string("a ") + dhConventionName(r.convention) + " D-H table";
}

}  // namespace

namespace {
/// `kinelab help convert`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kConvertHelp =
    R"(kinelab convert ROBOT -o OUT.yaml [--as dh|ets|screws] [--dh standard|modified]
               [--dh-rule positive-a|zero-offsets] | -o OUT.urdf [--tip LINK] [--package-path DIR[:DIR]]
  Writes the robot in another description, with the same tool pose at every q and its meshes
  re-expressed so that the picture stays the same.
  OUT.yaml  a robot file. --as dh (the default) derives a D-H table from the joint axes by the
            common-normal construction when the robot has none (a URDF, ETS or screws); where
            parallel, meeting or coincident axes leave a choice, it is made and written as a
            comment. --dh picks the convention (default: the robot's own, else standard).
            --dh-rule: positive-a (the default) points each x from axis i to axis i+1, so every
            a >= 0; zero-offsets keeps each theta offset at 0 where the zero pose allows, a then
            negative where it must be (UR's datasheet table from the UR5 URDF).
            --as ets or screws writes the elementary transforms or the screw axes.
  OUT.urdf  a URDF with one link per body and the joint origins at q = 0, which check_urdf accepts.
  The file is read back and the largest FK difference over 1000 random configurations printed.
  Example: kinelab convert tests/data/ur5-like.urdf -o ur5.yaml --dh modified
)";
}  // namespace

ConvertRequest parseConvertRequest(const CommandLine& line) {
  line.allowOnly(withUrdfOptions({"output", "dh", "as", "dh-rule"}));
  if (line.positional.size() != 1)
    throw UsageError("'convert' takes one ROBOT (a preset, a robot file or a URDF file)");
  ConvertRequest r(robotArgument(line));
  r.source = line.positional[0];
  r.output = line.textOption("output");
  r.urdf = r.output.ends_with(".urdf");
  if (!r.urdf && !r.output.ends_with(".yaml"))
    throw UsageError("'convert' needs -o FILE.yaml (a robot file) or -o FILE.urdf");
  const std::optional<DescriptionKind> kind = choiceIfGiven(line, "as", kDescriptionKindNames);
  const std::optional<DhConvention> convention = choiceIfGiven(line, "dh", kDhConventionNames);
  if (r.urdf && (kind || convention))
    throw UsageError("--as and --dh choose a robot file's description; a URDF has its own");
  if (kind) r.kind = *kind;
  if (convention && r.kind != DescriptionKind::DenavitHartenberg)
    throw UsageError("--dh goes with a D-H table, not --as " + line.textOption("as"));
  r.convention = convention ? *convention : r.robot.dh() ? r.robot.dh()->convention : DhConvention::Standard;
  if (const std::optional<DhSignRule> rule = choiceIfGiven(line, "dh-rule", kDhSignRuleNames)) {
    if (r.urdf || r.kind != DescriptionKind::DenavitHartenberg || r.robot.dh())
      throw UsageError("--dh-rule chooses how a D-H table is derived: for -o FILE.yaml of a robot without one");
    r.rule = *rule;
  }
  return r;
}

int runConvert(const CommandLine& line, std::ostream& out) {
  const ConvertRequest r = parseConvertRequest(line);
  if (r.urdf) {
    saveUrdfFile(r.robot, r.output);
    out << "Wrote " << r.output << ": " << r.robot.name() << " as URDF\n";
  } else {
    const DerivedRobot derived = withPrimaryDescription(r.robot, r.kind, r.convention, r.rule);
    std::vector<std::string> comments{"Converted by Kinelab from " + r.source + " (" + r.robot.source() + ") into " +
                                      descriptionText(r) + "."};
    for (const std::string& choice : derived.choices) comments.push_back("Choice: " + choice + ".");
    comments.push_back(
        "Largest FK difference from the source: " + differenceText(largestFkDifference(r.robot, derived.robot)) + ".");
    saveRobotFile(derived.robot, r.output, comments);
    out << "Wrote " << r.output << ": " << r.robot.name() << " as " << descriptionText(r) << '\n';
    if (!derived.choices.empty()) out << "Free choices (also in the file's comments):\n";
    for (const std::string& choice : derived.choices) out << "  " << choice << '\n';
  }
  const Robot back = r.urdf ? loadRobot(r.output) : loadRobotFile(r.output);
  out << "Largest FK difference from the source, read back from the file: "
      << differenceText(largestFkDifference(r.robot, back)) << '\n';
  return 0;
}

const char* convertCommandHelp(const std::string& command) {
  if (command == "convert") return kConvertHelp;
  return nullptr;
}

}  // namespace kinelab
