// The D-H checker on the command line: one student's file as a sentence or JSON, or a folder of
// them as one CSV row each.
#include "check_dh_command.hpp"

#include <algorithm>
#include <filesystem>

#include "atomic_file.hpp"
#include "dh_check.hpp"
#include "json_values.hpp"
#include "robot_argument.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"

namespace kinelab {
namespace {

constexpr const char* kCheckDhHelp =
    R"(kinelab check-dh STUDENT --against ROBOT [--json] [--tip LINK] [--package-path DIR[:DIR]]
kinelab check-dh FOLDER --against ROBOT --csv marks.csv
  Checks a student's D-H table against a robot (a preset, a robot file or a URDF). STUDENT is an
  ordinary robot file with a D-H table in either convention, in the file's units; a base or tool
  it leaves out is taken to be the robot's own frame 0 and flange.
  Correct means the same tool pose at every q (1e-9 over 1000 configurations within the limits),
  whatever free choices the table made: an equivalent table (x flipped, a negative a) is correct,
  and the checker says how it differs from the robot's table (its own, or one derived by common
  normals). Otherwise it names the first frame that no valid choice gives, the parameter of that
  row to change and why; a table in the other convention, a base or tool off, a joint typed R for
  P and a joint turning the other way are named as such.
  --json  {"correct", "equivalent_but_different", "first_wrong_row" (0 the base, 1..n the rows, n+1
          the tool; null when correct), "parameter" (a, alpha, d, theta, offset, type, direction,
          base or tool; null when correct), "message", "reference"}.
  --csv marks.csv  FOLDER's *.yaml files, one row each: file, correct, equivalent_but_different,
          first_wrong_row, parameter, message (a file that does not read is a row saying why).
  Exit status: 0 correct (for a folder: every file), 1 wrong, 2 bad input.
  Example: kinelab check-dh my-puma.yaml --against puma560
)";

Json resultJson(const DhCheckResult& r) {
  Json out{{"correct", r.correct}, {"equivalent_but_different", r.equivalent_but_different}};
  out["first_wrong_row"] = r.first_wrong_row ? Json(*r.first_wrong_row) : Json(nullptr);
  out["parameter"] = r.parameter ? Json(kDhCheckParameterNames.name(*r.parameter)) : Json(nullptr);
  out["message"] = r.message;
  out["reference"] = r.reference;
  return out;
}

/// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

int gradeFolder(const std::string& folder, const Robot& robot, const std::string& csv, std::ostream& out) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  if (files.empty()) throw std::invalid_argument(folder + ": no student files (*.yaml) in the folder");
  std::sort(files.begin(), files.end());
  std::string text = "file,correct,equivalent_but_different,first_wrong_row,parameter,message\n";
  int correct = 0;
  for (const auto& file : files) {
    std::string row;
    try {
      const DhCheckResult r = checkDhTable(loadStudentTable(file.string()), robot);
      correct += r.correct;
      row = std::string(r.correct ? "true" : "false") + "," + (r.equivalent_but_different ? "true" : "false") + "," +
            (r.first_wrong_row ? std::to_string(*r.first_wrong_row) : "") + "," +
            (r.parameter ? kDhCheckParameterNames.name(*r.parameter) : "") + "," + csvField(r.message);
    } catch (const std::exception& e) {
      row = "false,false,,," + csvField(std::string("bad input: ") + e.what());
    }
    text += csvField(file.filename().string()) + "," + row + "\n";
  }
  writeFileAtomically(csv, text);
  out << "Wrote " << csv << ": " << files.size() << " files, " << correct << " correct\n";
  return correct == static_cast<int>(files.size()) ? 0 : 1;
}

}  // namespace

int runCheckDh(const CommandLine& line, std::ostream& out) {
  line.allowOnly(withUrdfOptions({"against", "json", "csv"}));
  if (line.positional.size() != 1) throw UsageError("'check-dh' takes one STUDENT file (or a FOLDER with --csv)");
  if (!line.flag("against")) throw UsageError("'check-dh' needs --against ROBOT, the robot the table describes");
  const Robot robot = loadRobot(line.textOption("against"), urdfOptions(line));
  const std::string& student = line.positional[0];
  if (std::filesystem::is_directory(student)) {
    if (!line.flag("csv")) throw UsageError("a FOLDER of student files is graded with --csv marks.csv");
    return gradeFolder(student, robot, line.textOption("csv"), out);
  }
  if (line.flag("csv")) throw UsageError("--csv grades a FOLDER of student files; " + student + " is a file");
  const DhCheckResult r = checkDhTable(loadStudentTable(student), robot);
  if (line.flag("json"))
    out << jsonText(resultJson(r)) << '\n';
  else
    out << (r.correct ? "correct" : "wrong") << ": " << r.message << "\n  (checked against " << robot.name() << ": "
        << r.reference << ")\n";
  return r.correct ? 0 : 1;
}

const char* checkDhCommandHelp(const std::string& command) { return command == "check-dh" ? kCheckDhHelp : nullptr; }

}  // namespace kinelab
