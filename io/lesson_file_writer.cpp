// Writing lesson files with yaml-cpp's emitter, a step at a time in the reader's order.
#include "lesson_file_writer.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>

#include "atomic_file.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"
#include "text_file.hpp"
#include "yaml_emit.hpp"

namespace kinelab {
namespace {

/// The step's subject as the file names it: a file from the lesson's folder, a built-in as it is.
std::string subjectText(const LessonStep& step, const std::string& folder) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(step.subject, error)) return step.subject;
  const std::string relative =
      pathRelativeTo(folder, std::filesystem::absolute(step.subject).lexically_normal().string());
  // "arm" alone would read as a built-in's name: a file's name says it is a path.
  return relative.find('/') == std::string::npos ? "./" + relative : relative;
}

AuthoredScene subjectOf(const LessonStep& s) {
  if (s.is_scene) return loadScene(s.subject);
  return AuthoredScene{s.subject, "", loadRobot(s.subject), "", "", std::nullopt, {}};
}

void configuration(YAML::Emitter& out, const std::vector<double>& q, const Robot& robot) {
  if (q.size() != static_cast<std::size_t>(robot.dof()))
    throw std::invalid_argument("a step's q has " + std::to_string(q.size()) + " values; its robot has " +
                                std::to_string(robot.dof()) + " joints");
  out << YAML::Key << "q" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (std::size_t j = 0; j < q.size(); ++j)
    out << (robot.joints()[static_cast<int>(j)].isRevolute() ? emit::degrees(q[j]) : emit::number(q[j]));
  out << YAML::EndSeq;
}

void derivation(YAML::Emitter& out, const LessonStep& step) {
  out << YAML::Key << "derivation" << YAML::Value;
  if (!step.derivation_as) {
    out << YAML::DoubleQuoted << step.derivation;
    return;
  }
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "step" << YAML::Value << YAML::DoubleQuoted << step.derivation
      << YAML::Key << "as" << YAML::Value << descriptionKindName(*step.derivation_as) << YAML::EndMap;
}

void construction(YAML::Emitter& out, const LessonConstruction& c) {
  out << YAML::Key << "construction" << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (c.both)
    out << YAML::Key << "convention" << YAML::Value << "both";
  else
    out << YAML::Key << "row" << YAML::Value << c.row << YAML::Key << "convention" << YAML::Value
        << dhConventionName(c.convention);
  out << YAML::EndMap;
}

void task(YAML::Emitter& out, const LessonTask& t) {
  out << YAML::Key << "task" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << kTaskKindNames.name(t.kind)
      << YAML::Value;
  switch (t.kind) {
    case TaskKind::Reach:
      emit::point(out, t.position);
      out << YAML::Key << "within" << YAML::Value << emit::number(t.within);
      break;
    case TaskKind::Number:
      out << emit::number(t.answer) << YAML::Key << "within" << YAML::Value << emit::number(t.within);
      break;
    case TaskKind::DhRow: out << t.row; break;
    case TaskKind::Branch:
      emit::point(out, t.position);
      if (t.tool_angle) out << YAML::Key << "tool_angle" << YAML::Value << emit::degrees(*t.tool_angle);
      if (t.rpy) {
        out << YAML::Key << "rpy" << YAML::Value;
        emit::angles(out, {t.rpy->x(), t.rpy->y(), t.rpy->z()});
      }
      break;
  }
  out << YAML::Key << "prompt" << YAML::Value << YAML::DoubleQuoted << t.prompt << YAML::EndMap;
}

void step(YAML::Emitter& out, const LessonStep& s, const AuthoredScene& subject, const std::string& folder) {
  const Robot& robot = subject.robot;
  out << YAML::BeginMap << YAML::Key << "title" << YAML::Value << YAML::DoubleQuoted << s.title << YAML::Key
      << (s.is_scene ? "scene" : "robot") << YAML::Value << YAML::DoubleQuoted << subjectText(s, folder);
  if (s.q) configuration(out, *s.q, robot);
  if (s.motion) emit::motion(out, robot, *s.motion, subject.motion ? &*subject.motion : nullptr);
  emit::display(out, s.display, s.is_scene || s.motion);
  // Double-quoted, a caption's lines too (as \n): a block would not read back when it starts with a space.
  if (!s.caption.empty()) out << YAML::Key << "caption" << YAML::Value << YAML::DoubleQuoted << s.caption;
  if (!s.notes.empty()) out << YAML::Key << "notes" << YAML::Value << YAML::DoubleQuoted << s.notes;
  if (!s.derivation.empty()) derivation(out, s);
  if (s.construction) construction(out, *s.construction);
  if (s.plot) out << YAML::Key << "plot" << YAML::Value << kPlotTabNames.name(*s.plot);
  if (s.task) task(out, *s.task);
  out << YAML::EndMap;
}

}  // namespace

std::string lessonFileText(const Lesson& lesson, const std::string& folder) {
  if (lesson.steps.empty()) throw std::invalid_argument("a lesson has at least one step: add one first");
  if (lesson.steps.size() > kMaxLessonSteps)
    throw std::invalid_argument("a lesson has at most " + std::to_string(kMaxLessonSteps) + " steps; this one has " +
                                std::to_string(lesson.steps.size()));
  std::map<std::string, AuthoredScene> subjects;  // each read once: which joints turn, the run a step changes
  YAML::Emitter out;
  out << YAML::Comment("Written by Kinelab. Angles in degrees, lengths in m.") << YAML::Newline;
  out << YAML::BeginMap << YAML::Key << "lesson" << YAML::Value << YAML::DoubleQuoted << lesson.title;
  if (!lesson.description.empty())
    out << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << lesson.description;
  out << YAML::Key << "units" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "angle" << YAML::Value
      << "deg" << YAML::Key << "length" << YAML::Value << "m" << YAML::EndMap;
  out << YAML::Key << "steps" << YAML::Value << YAML::BeginSeq;
  for (const LessonStep& s : lesson.steps) {
    auto found = subjects.find(s.subject);
    if (found == subjects.end()) found = subjects.emplace(s.subject, subjectOf(s)).first;
    step(out, s, found->second, folder);
  }
  out << YAML::EndSeq << YAML::EndMap;
  return emit::finished(out, "lesson file writer");
}

void saveLessonFile(const Lesson& lesson, const std::string& path) {
  const std::string folder = std::filesystem::absolute(path).parent_path().string();
  const std::string text = lessonFileText(lesson, folder);
  try {
    parseLessonFile(text, path);  // what a lesson file cannot say is refused, not written
  } catch (const FileError& e) {
    throw std::runtime_error(std::string("the lesson was not saved, since it would not read back: ") + e.what());
  }
  writeFileAtomically(path, text);
}

}  // namespace kinelab
