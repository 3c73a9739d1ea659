// A lesson as one HTML file: what it carries (the user's own files under /lesson/, none for a
// built-in lesson), that its payload unpacks to the page's own bytes, and its refusals (no page
// built, a page of another version, more than 3 MB). The page is a stand-in here; the real one
// is opened from disk in Chromium by the web tests.
#include <gtest/gtest.h>
#include <zlib.h>

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "lesson_html.hpp"

namespace kinelab {
namespace {

namespace fs = std::filesystem;

const std::string kOwnLesson = KINELAB_TEST_DATA "/lesson-own-files/lessons/course.yaml";

/// A site folder with an index.html as the page's and the three files it loads.
struct StandInSite {
  fs::path folder = fs::temp_directory_path() / ("kinelab-site-" + std::to_string(::getpid()));
  StandInSite(const std::string& wasm, const std::string& data,
              const std::string& index_script = R"(<script async src="kinelab.js"></script>)") {
    fs::remove_all(folder);
    fs::create_directories(folder);
    write("index.html", "<!doctype html>\n<title>Kinelab</title>\n<body>\n" + index_script + "\n</body>\n");
    write("kinelab.wasm", wasm);
    write("kinelab.data", data);
    write("kinelab.js", "var Module = typeof Module != 'undefined' ? Module : {}; // the app's script\n");
  }
  ~StandInSite() { fs::remove_all(folder); }
  void write(const std::string& name, const std::string& bytes) const {
    std::ofstream(folder / name, std::ios::binary) << bytes;
  }
};

std::string base64Decoded(const std::string& text) {
  std::string bytes;
  unsigned word = 0;
  int bits = 0;
  const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (const char c : text) {
    const char* at = std::strchr(digits, c);
    if (c == '=' || !at) break;
    word = word << 6 | static_cast<unsigned>(at - digits);
    if ((bits += 6) >= 8) bytes += static_cast<char>(word >> (bits -= 8) & 0xff);
  }
  return bytes;
}

std::string inflated(const std::string& bytes, std::size_t size) {
  std::string out(size, '\0');
  uLongf length = size;
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &length, reinterpret_cast<const Bytef*>(bytes.data()),
                       bytes.size()),
            Z_OK);
  out.resize(length);
  return out;
}

/// The bytes of the payload element whose opening tag holds `marker`, unpacked.
std::string unpacked(const std::string& html, const std::string& marker, std::size_t size) {
  const std::size_t tag = html.find(marker);
  if (tag == std::string::npos) return "(no element " + marker + ")";
  const std::size_t start = html.find('>', tag) + 1;
  return inflated(base64Decoded(html.substr(start, html.find("</script>", start) - start)), size);
}

TEST(LessonHtml, ABuiltInLessonCarriesNoFilesOfItsOwn) {
  const LessonPayload payload = lessonPayload("seed-report");
  EXPECT_EQ(payload.page_lesson, "seed-report");
  EXPECT_TRUE(payload.files.empty()) << payload.files.front().page_path;
  EXPECT_EQ(payload.title, "The seed report: a SCARA from its table to CLIK");
}

TEST(LessonHtml, ALessonFileCarriesItsScenesRobotsAndMeshesAsTheyLie) {
  const LessonPayload payload = lessonPayload(kOwnLesson);
  EXPECT_EQ(payload.page_lesson, "/lesson/lessons/course.yaml");
  std::vector<std::string> paths;
  for (const EmbeddedFile& file : payload.files) paths.push_back(file.page_path);
  std::sort(paths.begin(), paths.end());
  EXPECT_EQ(paths, (std::vector<std::string>{"/lesson/lessons/course.yaml", "/lesson/meshes/wedge.stl",
                                             "/lesson/robots/arm.yaml", "/lesson/scenes/arm-circle.yaml"}));
  for (const EmbeddedFile& file : payload.files) {
    std::ifstream in(KINELAB_TEST_DATA "/lesson-own-files" + file.page_path.substr(7), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(file.bytes, bytes) << file.page_path;
  }
}

TEST(LessonHtml, ThePayloadUnpacksToThePagesOwnBytes) {
  const std::string wasm(200000, 'w'), data = "the page's data file";
  const StandInSite site(wasm, data);
  const LessonPayload payload = lessonPayload(kOwnLesson);
  const std::string html = lessonHtml(site.folder.string(), payload);
  EXPECT_EQ(unpacked(html, "id=\"kinelab-wasm\"", wasm.size()), wasm);
  EXPECT_EQ(unpacked(html, "id=\"kinelab-data\"", data.size()), data);
  EXPECT_NE(unpacked(html, "id=\"kinelab-js\"", 1000).find("the app's script"), std::string::npos);
  for (const EmbeddedFile& file : payload.files)
    EXPECT_EQ(unpacked(html, "data-path=\"" + file.page_path + "\"", file.bytes.size() + 1), file.bytes);
  EXPECT_NE(html.find("data-lesson=\"/lesson/lessons/course.yaml\""), std::string::npos);
  EXPECT_NE(html.find("<title>A course's own arm - Kinelab</title>"), std::string::npos) << "the lesson's title";
  EXPECT_EQ(html.find("src=\"kinelab.js\""), std::string::npos) << "nothing may be fetched from file://";
  EXPECT_LT(html.size(), 20000u) << "200 kB of one byte compresses to almost nothing";
}

TEST(LessonHtml, MoreThanThreeMegabytesIsRefusedNamingWhy) {
  std::mt19937 random(7);
  std::string noise(3u << 20, '\0');  // incompressible: the file cannot get under the limit
  for (char& c : noise) c = static_cast<char>(random());
  const StandInSite site(noise, "data");
  try {
    lessonHtml(site.folder.string(), lessonPayload(kOwnLesson));
    FAIL() << "a 4 MB file was written";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("kB, more than 3 MB: the page takes 40"), std::string::npos) << what;  // 3 MB of noise, base64
    EXPECT_NE(what.find("kB of it, the lesson's own files "), std::string::npos) << what;
    EXPECT_NE(what.find("; the largest of them: /lesson/"), std::string::npos) << what;
  }
}

TEST(LessonHtml, APageNotBuiltOrOfAnotherVersionIsNamed) {
  const fs::path nowhere = fs::temp_directory_path() / "kinelab-no-site-here";
  try {
    lessonHtml(nowhere.string(), lessonPayload("seed-report"));
    FAIL() << "no page, yet a file";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "the page is not built: no " + (nowhere / "index.html").string() +
                                         " (./setup.sh web builds it; KINELAB_SITE names another build's site folder)");
  }
  const StandInSite other("wasm", "data", R"(<script src="app.js"></script>)");
  EXPECT_THROW(
      {
        try {
          lessonHtml(other.folder.string(), lessonPayload("seed-report"));
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("does not load kinelab.js as this version's page does"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      std::runtime_error);
}

}  // namespace
}  // namespace kinelab
