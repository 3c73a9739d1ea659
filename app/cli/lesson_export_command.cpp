// The lesson exports: its options checked, then its slides drawn by the headless app.
#include "lesson_export_command.hpp"

#include <chrono>
#include <filesystem>

#include "atomic_file.hpp"
#include "elapsed.hpp"
#include "lesson_check.hpp"
#include "lesson_command.hpp"
#include "lesson_file.hpp"
#include "lesson_html.hpp"
#include "lesson_slides.hpp"
#include "number_range.hpp"
#include "render_options.hpp"
#include "usage_error.hpp"

namespace kinelab {
namespace {

/// The folder made (with its parents) when missing; throws naming it when it cannot be.
void makeFolder(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (!std::filesystem::is_directory(folder, error))
    throw std::runtime_error("--slides: cannot make the folder " + folder +
                             (error ? ": " + error.message() : std::string(": a file of that name is there")));
}

/// The lesson's slides, listed, with how long they took.
void writeSlides(const CommandLine& line, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  SlidesRequest request;
  request.lesson = line.positional[0];
  request.folder = line.textOption("slides");
  if (request.folder.empty()) throw UsageError("--slides: expected the folder the slides go into");
  if (line.options.count("size")) std::tie(request.width, request.height) = imageSize(line.textOption("size"));
  if (line.options.count("ui-scale"))
    request.ui_scale = static_cast<float>(line.numberOption("ui-scale", 1.0, ranges::kUiScale));
  makeFolder(request.folder);  // before EGL starts: a folder that cannot be made is refused first
  HeadlessPlatform headless(request.width, request.height, 1);  // the app multisamples its 3-D view itself
  const std::vector<std::string> written = writeLessonSlides(request, headless);
  for (const std::string& path : written) out << "wrote " << path << '\n';
  out << written.size() << " files (" << request.width << "x" << request.height << " slides) in "
      << static_cast<long>(millisecondsSince(start)) << " ms\n";
}

/// The lesson as one HTML file, with its size and what it carries.
void writeHtml(const CommandLine& line, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  const std::string output = line.textOption("html");
  if (output.empty()) throw UsageError("--html: expected the HTML file to write");
  checkWritableFolder(output);
  const LessonPayload payload = lessonPayload(line.positional[0]);
  const std::string html = lessonHtml(siteDirectory(), payload);
  writeFileAtomically(output, html);
  out << "wrote " << output << " (" << html.size() / 1024 << " kB: the page, its data, the lesson"
      << (payload.files.empty() ? " built in" : " and " + std::to_string(payload.files.size()) + " file(s) of its own")
      << ") in " << static_cast<long>(millisecondsSince(start)) << " ms\n";
}

}  // namespace

bool asksForLessonExport(const CommandLine& line) {
  return line.options.count("slides") > 0 || line.options.count("html") > 0;
}

int runLessonExport(const CommandLine& line, std::ostream& out) {
  line.allowOnly(lessonValuedOptions());
  if (line.positional.size() != 1) throw UsageError("'lesson' takes one LESSON (a built-in lesson or a lesson file)");
  if (!line.options.count("slides") && (line.options.count("size") || line.options.count("ui-scale")))
    throw UsageError("--size and --ui-scale are the slides': they go with --slides DIR");
  checkLesson(loadLesson(line.positional[0]));  // a bad lesson is named before any work
  if (line.options.count("html")) writeHtml(line, out);
  if (line.options.count("slides")) writeSlides(line, out);
  return 0;
}

}  // namespace kinelab
