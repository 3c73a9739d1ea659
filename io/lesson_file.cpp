// Lesson files (YAML) into steps, each checked against the scene or robot it shows.
#include "lesson_file.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "math_reader.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"
#include "value_text.hpp"
#include "yaml_fields.hpp"

namespace kinelab {

std::vector<CaptionPart> captionParts(const std::string& caption) {
  std::vector<CaptionPart> parts;
  std::size_t at = 0;
  while (at < caption.size()) {
    const std::size_t open = caption.find('$', at);
    if (open == std::string::npos) {
      parts.push_back({caption.substr(at), false});
      break;
    }
    if (open > at) parts.push_back({caption.substr(at, open - at), false});
    const std::size_t close = caption.find('$', open + 1);
    if (close == std::string::npos)
      throw std::invalid_argument("the $ at character " + std::to_string(open + 1) + " opens maths that no $ closes");
    parts.push_back({caption.substr(open + 1, close - open - 1), true});
    at = close + 1;
  }
  return parts;
}

std::string captionMathsProblem(const std::string& caption) {
  try {
    for (const CaptionPart& part : captionParts(caption))
      if (part.math) typeset::readMath(part.text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

namespace {

/// The scene file's keys for a run, which a step may give to change its subject's.
constexpr const char* kRunKeys[] = {"path", "initial", "clik", "obstacles"};

/// What a step shows its maths and arm from: the robot, and the scene's run where there is one.
struct Subject {
  std::string name;  ///< as the app opens it: a built-in's name, or an absolute path
  bool is_scene = false;
  std::optional<AuthoredScene> scene;
  std::optional<Robot> bare_robot;  ///< a robot's, where there is no scene
  const Robot& robot() const { return scene ? scene->robot : *bare_robot; }
};

/// A file named relative to the lesson's folder, taken from there (as the lesson's own path is
/// written, so that messages name it as the user did); a built-in's name as it is.
std::string resolved(const std::string& name, const std::string& lesson_file) {
  if (!namesFilePath(name)) return name;
  std::filesystem::path path(name);
  if (path.is_relative()) path = std::filesystem::path(lesson_file).parent_path() / path;
  return path.lexically_normal().string();
}

/// The step's `scene:` or `robot:`, loaded once per lesson; a step without either shows the last one.
const Subject& readSubject(const Field& step, const std::string& file, std::map<std::string, Subject>& loaded,
                           const Subject* last) {
  if (step.has("scene") && step.has("robot")) step.child("robot").fail("a step shows a scene or a robot, not both");
  if (!step.has("scene") && !step.has("robot")) {
    if (!last) step.fail("the first step needs a 'scene' or a 'robot'");
    return *last;
  }
  const bool is_scene = step.has("scene");
  const Field field = step.child(is_scene ? "scene" : "robot");
  const std::string name = resolved(field.text(), file);
  if (namesFilePath(name) && !std::filesystem::exists(name))
    field.fail("there is no file " + quote(field.text()) + " (a path is taken from the lesson file's folder)");
  const std::string key = (is_scene ? "scene " : "robot ") + name;
  if (const auto found = loaded.find(key); found != loaded.end()) return found->second;
  Subject subject{name, is_scene, std::nullopt, std::nullopt};
  try {
    if (is_scene)
      subject.scene = loadScene(name);
    else
      subject.bare_robot = loadRobot(name);
  } catch (const FileError& e) {
    field.fail(e.what());
  } catch (const std::invalid_argument& e) {
    field.fail(e.what());
  }
  return loaded.emplace(key, std::move(subject)).first->second;
}

/// `q:` in the lesson's units, each joint's value within its range.
std::vector<double> readConfiguration(const Field& field, const Robot& robot, const Units& units) {
  field.expectNumberCount(static_cast<std::size_t>(robot.dof()));
  std::vector<double> q;
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joints()[i];
    const Field value = field.element(static_cast<std::size_t>(i));
    const double unit = joint.isRevolute() ? units.angle : units.length;
    q.push_back(value.number() * unit);
    if (!joint.continuous && (q.back() < joint.lower || q.back() > joint.upper))
      value.fail(joint.name + " = " + value.text() + " is outside its limits [" + valueText(joint.lower / unit) + ", " +
                 valueText(joint.upper / unit) + "] (in the lesson's units)");
  }
  return q;
}

std::optional<LessonConstruction> readConstruction(const Field& field, const Robot& robot) {
  field.expectMap({"row", "convention"});
  LessonConstruction c;
  const std::string convention = field.has("convention")
                                     ? field.child("convention").choice({"standard", "modified", "both"})
                                     : std::string("standard");
  c.both = convention == "both";
  c.convention = convention == "modified" ? DhConvention::Modified : DhConvention::Standard;
  if (c.both) {
    if (field.has("row")) field.child("row").fail("both conventions side by side show every row: no row is picked");
    return c;
  }
  const double row = field.child("row").number();
  if (row != std::floor(row) || row < 1 || row > robot.dof())
    field.child("row").fail("a row of this robot's table is a whole number from 1 to " + std::to_string(robot.dof()));
  c.row = static_cast<int>(row);
  return c;
}

/// Text on one line (a title, notes), or a caption that may span lines and holds $...$ maths that
/// must read.
std::string readLine(const Field& field) {
  std::string text = field.text();
  while (!text.empty() && text.back() == '\n') text.pop_back();  // a block scalar's last newline
  if (text.find('\n') != std::string::npos)
    field.fail("a title, description or notes fit on one line (a caption is the one text that may span lines)");
  return text;
}

std::string readCaption(const Field& field) {
  std::string text = field.text();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  if (const std::string problem = captionMathsProblem(text); !problem.empty())
    field.fail("its maths does not read: " + problem);
  return text;
}

/// `derivation:` a step's title, or {step: TITLE, as: dh|ets|screws}.
void readDerivation(const Field& field, LessonStep& step) {
  if (!field.isMap()) {
    step.derivation = readLine(field);
    return;
  }
  field.expectMap({"step", "as"});
  step.derivation = readLine(field.child("step"));
  if (field.has("as")) step.derivation_as = field.child("as").choice(kDescriptionKindNames);
}

/// The step's own run: its `path:`, `initial:`, `clik:` and `obstacles:` over its subject's run; none
/// when it gives none of them. A bare robot's step gets a run from a path.
std::optional<SceneMotion> readStepRun(const Field& f, const Subject& subject, const std::optional<Units>& units) {
  std::optional<Field> edit;
  for (const char* key : kRunKeys)
    if (!edit && f.has(key)) edit = f.child(key);
  if (!edit) return std::nullopt;
  if (!units) edit->fail("needs the lesson's 'units' (angle deg or rad, length m or mm)");
  if (!subject.scene && !f.has("path"))
    edit->fail("a bare robot has no run to change: give the step a 'path', or show a scene");
  return readMotion(f, subject.robot(), subject.scene ? &*subject.scene->motion : nullptr, *units);
}

LessonStep readStep(const Field& f, const std::string& file, const std::optional<Units>& units,
                    std::map<std::string, Subject>& loaded, const Subject*& last) {
  f.expectMap({"title", "scene", "robot", "q", "path", "initial", "clik", "obstacles", "display", "caption", "notes",
               "derivation", "construction", "plot", "task"});
  const Subject& subject = readSubject(f, file, loaded, last);
  last = &subject;
  LessonStep step;
  step.title = readLine(f.child("title"));
  step.line = f.line();
  step.subject = subject.name;
  step.is_scene = subject.is_scene;
  for (const char* key : {"q", "display", "task"})
    if (f.has(key) && !units) f.child(key).fail("needs the lesson's 'units' (angle deg or rad, length m or mm)");
  if (f.has("q")) step.q = readConfiguration(f.child("q"), subject.robot(), *units);
  step.motion = readStepRun(f, subject, units);
  const SceneMotion* run = step.motion ? &*step.motion : subject.scene ? &*subject.scene->motion : nullptr;
  step.display = subject.scene ? subject.scene->display : DisplaySettings{};
  if (f.has("path")) step.display.time = run->path.duration();  // as a scene without a time shows its path
  if (f.has("display"))
    step.display = readDisplay(f.child("display"), step.display, run ? &run->path : nullptr, *units);
  if (f.has("caption")) step.caption = readCaption(f.child("caption"));
  if (f.has("notes")) step.notes = readLine(f.child("notes"));
  if (f.has("derivation")) readDerivation(f.child("derivation"), step);
  if (f.has("construction")) step.construction = readConstruction(f.child("construction"), subject.robot());
  if (f.has("plot")) {
    if (!run) f.child("plot").fail("a bare robot has no run to plot (a scene has, or a step's own path)");
    step.plot = f.child("plot").choice(kPlotTabNames);
  }
  if (f.has("task")) {
    step.task = readLessonTask(f.child("task"), subject.robot(), *units);
    const LessonTask& t = *step.task;
    if (t.kind == TaskKind::Branch && !t.tool_angle && !t.rpy && !step.q)
      f.child("task").fail(
          "a branch task's target turns the tool as the step's q does: give the step a q, "
          "or the target a tool_angle or rpy");
  }
  return step;
}

}  // namespace

Lesson parseLessonFile(const std::string& text, const std::string& file) {
  const Field root = parseYaml(text, file);
  if (!root.isMap() || !root.has("lesson"))
    root.fail("a lesson file is a map with keys lesson (its title), units and steps");
  root.expectMap({"lesson", "description", "units", "steps"});
  Lesson lesson{
      readLine(root.child("lesson")), root.has("description") ? readLine(root.child("description")) : "", file, {}};
  const std::optional<Units> units = root.has("units") ? std::optional(readUnits(root.child("units"))) : std::nullopt;
  const Field steps = root.child("steps");
  const std::size_t count = steps.sequenceSize(kMaxLessonSteps);
  if (count == 0) steps.fail("a lesson has at least one step");
  std::map<std::string, Subject> loaded;
  const Subject* last = nullptr;
  for (std::size_t i = 0; i < count; ++i) lesson.steps.push_back(readStep(steps.element(i), file, units, loaded, last));
  return lesson;
}

Lesson loadLessonFile(const std::string& path) { return parseLessonFile(readTextFile(path), path); }

std::vector<std::string> lessonNames() { return assetNames("lessons"); }

Lesson loadLesson(const std::string& name_or_path) {
  return loadLessonFile(resolveAsset("lessons", name_or_path, "lesson file or built-in lesson", "lessons"));
}

bool namesLesson(const std::string& name_or_path) { return namesAssetOfKind("lessons", name_or_path, "lesson"); }

}  // namespace kinelab
