// The single file: the page's index.html with its script tag replaced by the page itself, inline
// and compressed (zlib's format, which the browser's DecompressionStream('deflate') unpacks), and
// a loader that hands the app its WebAssembly and data without a fetch.
#include "lesson_html.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "lesson_check.hpp"
#include "lesson_file.hpp"
#include "plain_mesh_reader.hpp"
#include "robot_library.hpp"
#include "scene_document.hpp"
#include "svg_writer.hpp"
#include "text_file.hpp"

namespace kinelab {
namespace {

namespace fs = std::filesystem;

/// Where the page's index.html loads the app; the single file loads it from inside itself.
constexpr const char* kScriptTag = R"(<script async src="kinelab.js"></script>)";

std::string base64(const std::string& bytes) {
  static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t word = 0;
    for (std::size_t k = 0; k < 3; ++k) word = word << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) text += k <= n ? digits[(word >> (18 - 6 * k)) & 63] : '=';
  }
  return text;
}

/// `bytes` in zlib's format at its best compression.
std::string compressed(const std::string& bytes, const std::string& what) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(bytes.data()),
                static_cast<uLong>(bytes.size()), Z_BEST_COMPRESSION) != Z_OK)
    throw std::runtime_error("compressing " + what + " failed");
  out.resize(size);
  return out;
}

std::string siteFile(const std::string& site, const std::string& name) {
  const fs::path path = fs::path(site) / name;
  std::error_code error;
  if (!fs::is_regular_file(path, error))
    throw std::runtime_error("the page is not built: no " + path.string() +
                             " (./setup.sh web builds it; KINELAB_SITE names another build's site folder)");
  return readTextFile(path.string());
}

bool isInside(const fs::path& path, const fs::path& folder) {
  const fs::path relative = path.lexically_relative(folder);
  return !relative.empty() && *relative.begin() != "..";
}

/// The deepest folder holding every one of `paths` (absolute, normalised).
fs::path commonFolder(const std::vector<fs::path>& paths) {
  fs::path common = paths.front().parent_path();
  for (const fs::path& path : paths)
    while (!isInside(path, common) && common.has_relative_path()) common = common.parent_path();
  return common;
}

/// An inline payload element: `bytes` compressed, as base64 text the browser does not parse.
std::string payloadElement(const std::string& attributes, const std::string& bytes, const std::string& what) {
  return "<script type=\"application/octet-stream\" " + attributes + ">" + base64(compressed(bytes, what)) +
         "</script>\n";
}

/// Unpacks the payload, writes the lesson's files into the page's file system before the app's
/// start, opens the lesson unless the address names one, and runs the app's script in the page's
/// global scope (an indirect eval: the script's `var Module` must be the page's).
constexpr const char* kLoader = R"(<script>
  // One file, opened from disk: the app, its data and the lesson's files are inline, compressed;
  // nothing is fetched (file:// forbids it).
  async function kinelabUnpack(element) {
    const text = atob(element.textContent);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }
  (async () => {
    if (typeof DecompressionStream !== 'function')
      throw 'this browser has no DecompressionStream (Chrome 80, Firefox 113 and Safari 16.4 have it)';
    const part = (id) => kinelabUnpack(document.getElementById(id));
    const [wasm, data, script] = await Promise.all([part('kinelab-wasm'), part('kinelab-data'), part('kinelab-js')]);
    const files = await Promise.all(Array.from(document.querySelectorAll('script.kinelab-file'),
                                               async (element) => [element.dataset.path, await kinelabUnpack(element)]));
    Module.wasmBinary = wasm;
    Module.getPreloadedPackage = () => data.buffer;
    Module.preRun = [() => {
      for (const [path, bytes] of files) {
        Module.FS.mkdirTree(path.substring(0, path.lastIndexOf('/')));
        Module.FS.writeFile(path, bytes);
      }
    }];
    const query = new URLSearchParams(location.search);
    if (!query.has('lesson')) {
      query.set('lesson', document.getElementById('kinelab-lesson').dataset.lesson);
      history.replaceState(null, '', '?' + query.toString());  // the app reads its lesson from the address
    }
    (0, eval)(new TextDecoder().decode(script));
  })().catch((what) => { message.textContent = 'Kinelab could not start: ' + what; });
</script>
)";

/// Why the file is not written: how much of it the page takes, how much the lesson's own files
/// (compressed, as they would go in), and the largest of those.
std::runtime_error tooLarge(std::size_t size, std::size_t page_share, const LessonPayload& payload) {
  std::vector<const EmbeddedFile*> largest;
  for (const EmbeddedFile& file : payload.files) largest.push_back(&file);
  std::sort(largest.begin(), largest.end(), [](auto* a, auto* b) { return a->bytes.size() > b->bytes.size(); });
  std::string named;
  for (std::size_t k = 0; k < std::min<std::size_t>(3, largest.size()); ++k)
    named += (k ? ", " : "; the largest of them: ") + largest[k]->page_path + " (" +
             std::to_string(largest[k]->bytes.size() >> 10) + " kB before compression)";
  return std::runtime_error("the lesson as one file would be " + std::to_string(size >> 10) + " kB, more than " +
                            std::to_string(kMaxLessonHtmlBytes >> 20) + " MB: the page takes " +
                            std::to_string(page_share >> 10) + " kB of it, the lesson's own files " +
                            std::to_string((size - page_share) >> 10) + " kB" + named);
}

}  // namespace

std::string siteDirectory() {
  if (const char* env = std::getenv("KINELAB_SITE"); env && *env) return env;
  return KINELAB_SITE_DIR;
}

LessonPayload lessonPayload(const std::string& name_or_path) {
  std::vector<fs::path> read;
  LessonPayload payload;
  {
    RecordedReads reads;  // the lesson file, its scenes and robots, as the lesson reads them
    const Lesson lesson = loadLesson(name_or_path);
    checkLesson(lesson);
    payload.title = lesson.title;
    for (const std::string& path : reads.paths()) read.emplace_back(path);
    for (const LessonStep& step : lesson.steps) {
      const SceneDocument document = loadDocument(step.subject);
      for (const LinkVisual& visual : document.robot.visuals()) {
        if (visual.shape != VisualShape::Mesh) continue;
        if (!isPlainMeshFile(visual.mesh_file))  // the page reads STL and OBJ, not what assimp reads beside them
          throw std::runtime_error(
              step.subject + ": the mesh " + visual.mesh_file +
              " is not STL or OBJ, which is all the page reads: convert it to go in the HTML file");
        read.push_back(fs::absolute(visual.mesh_file).lexically_normal());
      }
    }
  }
  if (read.empty()) throw std::runtime_error("the lesson " + name_or_path + " read no file");
  // The built-in assets are in the page's data, at /assets; the user's files go under /lesson/ as
  // they lie relative to one another, so that their relative references hold there.
  const fs::path assets = fs::absolute(assetDirectory()).lexically_normal();
  std::vector<fs::path> own;
  for (const fs::path& path : read)
    if (!isInside(path, assets) && std::find(own.begin(), own.end(), path) == own.end()) own.push_back(path);
  const fs::path root = own.empty() ? fs::path() : commonFolder(own);
  const auto pagePath = [&](const fs::path& path) {
    return isInside(path, assets) ? "/assets/" + path.lexically_relative(assets).generic_string()
                                  : "/lesson/" + path.lexically_relative(root).generic_string();
  };
  std::uintmax_t total = 0;  // the files' sizes added before a byte is read: they cannot all fit
  for (const fs::path& path : own) {
    std::error_code error;
    total += fs::file_size(path, error);
  }
  if (total > kMaxLessonFilesBytes)
    throw std::runtime_error("the lesson's own files come to " + std::to_string(total >> 20) + " MB: more than " +
                             std::to_string(kMaxLessonFilesBytes >> 20) + " MB cannot fit in a " +
                             std::to_string(kMaxLessonHtmlBytes >> 20) + " MB file");
  for (const fs::path& path : own) payload.files.push_back({pagePath(path), readTextFile(path.string())});
  const fs::path& lesson_file = read.front();  // the lesson is read first
  payload.page_lesson =
      lesson_file.parent_path() == assets / "lessons" ? lesson_file.stem().string() : pagePath(lesson_file);
  return payload;
}

std::string lessonHtml(const std::string& site, const LessonPayload& payload) {
  std::string page = siteFile(site, "index.html");
  const std::size_t tag = page.find(kScriptTag);
  if (tag == std::string::npos)
    throw std::runtime_error(site +
                             "/index.html does not load kinelab.js as this version's page does: rebuild the page");
  std::string inline_page =
      "<span id=\"kinelab-lesson\" data-lesson=\"" + plot::xmlEscaped(payload.page_lesson) + "\"></span>\n";
  inline_page += payloadElement("id=\"kinelab-wasm\"", siteFile(site, "kinelab.wasm"), "the page's WebAssembly");
  inline_page += payloadElement("id=\"kinelab-data\"", siteFile(site, "kinelab.data"), "the page's data");
  inline_page += payloadElement("id=\"kinelab-js\"", siteFile(site, "kinelab.js"), "the page's script");
  const std::size_t before_own = inline_page.size();
  for (const EmbeddedFile& file : payload.files)
    inline_page += payloadElement("class=\"kinelab-file\" data-path=\"" + plot::xmlEscaped(file.page_path) + "\"",
                                  file.bytes, file.page_path);
  const std::size_t own_bytes = inline_page.size() - before_own;
  inline_page += kLoader;
  page.replace(tag, std::string(kScriptTag).size(), inline_page);
  const std::string title = "<title>Kinelab</title>";
  if (const std::size_t at = page.find(title); at != std::string::npos)
    page.replace(at, title.size(), "<title>" + plot::xmlEscaped(payload.title) + " - Kinelab</title>");
  if (page.size() > kMaxLessonHtmlBytes) throw tooLarge(page.size(), page.size() - own_bytes, payload);
  return page;
}

}  // namespace kinelab
