// A lesson as one self-contained HTML file: the page (its script, WebAssembly and data), the
// lesson and the lesson's own files inline, compressed, so that it opens from disk with no server
// (`kinelab lesson LESSON --html FILE`).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace kinelab {

/// A file the page writes into its own file system before the app starts.
struct EmbeddedFile {
  std::string page_path;  ///< where the page finds it: "/lesson/..."
  std::string bytes;
};

/// What the single file carries besides the page: the lesson as the page opens it (a built-in's
/// name, or its file's page path) and the files of the user's that the lesson reads.
struct LessonPayload {
  std::string page_lesson;
  std::string title;
  std::vector<EmbeddedFile> files;
};

/// Larger single files are refused: a file handed round a class must open on any laptop.
inline constexpr std::size_t kMaxLessonHtmlBytes = 3u << 20;
/// A lesson's own files larger than this together are refused before they are read.
inline constexpr std::size_t kMaxLessonFilesBytes = 64u << 20;

/// The built page's folder: $KINELAB_SITE when set, else the browser build this build knows.
std::string siteDirectory();

/// The lesson read and checked, with the files it reads outside the built-in assets (the lesson
/// file, its scenes and robots, their meshes) placed under /lesson/ as they lie relative to one
/// another; the built-in ones are the page's own data, as the page was built. Throws FileError or
/// std::invalid_argument for a bad lesson, std::runtime_error for a file it needs that cannot be
/// read, a mesh the page cannot read (not STL or OBJ) or own files past kMaxLessonFilesBytes.
LessonPayload lessonPayload(const std::string& name_or_path);

/// The page in `site` with the payload, as one HTML document. Throws std::runtime_error naming the
/// missing file when the page is not built, and when the document would pass kMaxLessonHtmlBytes
/// (naming the largest files it carries).
std::string lessonHtml(const std::string& site, const LessonPayload& payload);

}  // namespace kinelab
