// The page in a real browser: build-web/site served on 127.0.0.1 (web/serve.py) and loaded in
// headless Chromium on SwiftShader. Its screenshots against their goldens, and its self-check
// (?selftest) against the same commands run natively, number by number.
#include <gtest/gtest.h>

#include <algorithm>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core_commands.hpp"
#include "golden_harness.hpp"
#include "lesson_html.hpp"
#include "text_file.hpp"

namespace kinelab::test {
namespace {

namespace fs = std::filesystem;

/// web/serve.py on an ephemeral port for the whole test program.
class SiteServer {
 public:
  SiteServer() {
    const fs::path port_file = scratch_ / "port";
    pid_ = fork();
    if (pid_ == 0) {
      const std::string log = (scratch_ / "server.log").string();
      freopen(log.c_str(), "w", stderr);
      execlp("python3", "python3", KINELAB_SOURCE_DIR "/web/serve.py", KINELAB_WEB_SITE, "--port", "0", "--port-file",
             port_file.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    for (int tries = 0; tries < 100 && !fs::exists(port_file); ++tries)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream(port_file) >> port_;
  }
  ~SiteServer() {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  std::string url(const std::string& query = "") const {
    return "http://127.0.0.1:" + std::to_string(port_) + "/" + query;
  }
  bool running() const { return port_ > 0; }

 private:
  fs::path scratch_ = [] {
    const fs::path folder = fs::temp_directory_path() / ("kinelab-web-test-" + std::to_string(getpid()));
    fs::create_directories(folder);
    return folder;
  }();
  pid_t pid_ = -1;
  int port_ = 0;
};

SiteServer& server() {
  static SiteServer instance;
  return instance;
}

/// Headless Chromium with a profile of its own (no cache between runs) on `url`; `action` is
/// --screenshot=FILE or --dump-dom. The console (and Chromium's own log) is returned.
std::string runChromium(const std::string& url, const std::string& action, const std::string& size = "1280,720",
                        const std::string& flags = "") {
  const fs::path profile = fs::temp_directory_path() / ("kinelab-chromium-" + std::to_string(getpid()));
  const fs::path log = profile.string() + ".log";
  fs::remove_all(profile);
  // Virtual time runs the page's frames as fast as they draw, then stops: the budget is the
  // page's own time, not the wall's (the downloads and the compile are waited for apart).
  const std::string command = std::string(KINELAB_CHROMIUM) +
                              " --headless=new --no-sandbox --user-data-dir=" + profile.string() +
                              " --use-angle=swiftshader --enable-unsafe-swiftshader --window-size=" + size +
                              " --virtual-time-budget=15000 --enable-logging=stderr --v=0 " + flags + " " + action +
                              " '" + url + "' > /dev/null 2> " + log.string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  fs::remove_all(profile);
  const std::string text = readTextFile(log.string());
  fs::remove(log);
  return text;
}

/// The console's messages, in order: Chromium logs each as `...:CONSOLE:N] "TEXT", source: ...`.
std::vector<std::string> consoleLines(const std::string& log) {
  std::vector<std::string> lines;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    const std::size_t start = line.find(":CONSOLE:");
    const std::size_t open = line.find("] \"", start);
    const std::size_t close = line.rfind("\", source: ");
    if (start != std::string::npos && open != std::string::npos && close != std::string::npos && close > open)
      lines.push_back(line.substr(open + 3, close - open - 3));
  }
  return lines;
}

void expectGolden(const std::string& query, const std::string& name, const std::string& flags = "") {
  ASSERT_TRUE(server().running()) << "web/serve.py did not start";
  const std::string shot = (fs::temp_directory_path() / ("kinelab-web-" + name + ".png")).string();
  const std::string log = runChromium(server().url(query), "--screenshot=" + shot, "1280,720", flags);
  ASSERT_TRUE(fs::exists(shot)) << log;
  const Image actual = readPng(shot);
  fs::remove(shot);
  const std::string golden = KINELAB_WEB_GOLDEN_DIR "/" + name + ".png";
  if (goldenUpdateRequested()) {
    writePng(actual, golden);
    GTEST_SKIP() << "updated " << golden << ": look at it before committing";
  }
  // SwiftShader draws the same bytes run to run on one machine; the thresholds are the desktop
  // goldens', for the same reasons (another CPU may round a shading sum or an edge differently).
  EXPECT_TRUE(matchesGolden(actual, golden, name, KINELAB_GOLDEN_FAILURES));
}

TEST(WebPage, DefaultSceneMatchesItsGolden) { expectGolden("", "web-default-scene"); }

// A HiDPI screen: the canvas has a pixel for every device pixel (2560x1440 for a 1280x720 window),
// the text and widgets are drawn at twice the size in pixels, and so are the lines and points.
TEST(WebPage, DefaultSceneIsSharpAtDevicePixelRatio2) {
  expectGolden("", "web-default-scene-dpr2", "--force-device-scale-factor=2");
}

TEST(WebPage, UrlOpensASceneAtATimeInAView) {
  expectGolden("?scene=seed-inverse&t=12.5&view=top", "web-seed-inverse-top");
}

TEST(WebPage, BadUrlSaysWhyAndShowsTheDefaultScene) {
  // The status line is drawn, not logged: the reason is checked on the picture's golden.
  expectGolden("?scene=seed-inverse&view=sideways", "web-bad-url");
}

// ?lesson=NAME&step=K opens the lesson presented at that step, and the address bar follows it.
TEST(WebPage, ALessonOpensAtTheStepItsUrlNames) {
  ASSERT_TRUE(server().running()) << "web/serve.py did not start";
  const std::vector<std::string> lines =
      consoleLines(runChromium(server().url("?lesson=puma560-wrist&step=3&report"), "--dump-dom"));
  auto said = [&](const std::string& text) {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(said("\"lesson\":{\"title\":\"The Puma 560's spherical wrist\",\"step\":3,\"of\":7"));
  EXPECT_TRUE(said("\"construction\":{\"step\":5,\"convention\":\"standard\"}")) << "step 3 shows row 5";
  EXPECT_TRUE(said("url: ?lesson=puma560-wrist&step=3"));
}

/// A lesson written as one HTML file (`kinelab lesson LESSON --html`) from this build's page.
std::string singleFile(const std::string& lesson, const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("kinelab-" + name + "-" + std::to_string(getpid()) + ".html");
  std::ofstream(path, std::ios::binary) << lessonHtml(KINELAB_WEB_SITE, lessonPayload(lesson));
  return path.string();
}

// The single file, opened from disk with no server (file:// forbids every fetch): a lesson of the
// user's own opens at the step its address names, on its own scene (carried inside), and the
// address keeps the step.
TEST(WebPage, ALessonAsOneFileOpensFromDiskAtItsStep) {
  const std::string file = singleFile(KINELAB_SOURCE_DIR "/tests/data/lesson-own-files/lessons/course.yaml", "course");
  EXPECT_LE(fs::file_size(file), kMaxLessonHtmlBytes);
  const std::vector<std::string> lines = consoleLines(runChromium("file://" + file + "?step=2&report", "--dump-dom"));
  fs::remove(file);
  auto said = [&](const std::string& text) {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(said("first frame drawn")) << "the page did not start from disk";
  EXPECT_TRUE(said("\"lesson\":{\"title\":\"A course's own arm\",\"step\":2,\"of\":2"));
  EXPECT_TRUE(said("\"subject\":\"/lesson/scenes/arm-circle.yaml\"")) << "its own scene, carried inside";
  EXPECT_TRUE(said("\"status\":\"CLIK pseudo-inverse: RMS error")) << "its scene's run, on its own robot";
  EXPECT_TRUE(said("url: ?step=2&report=&lesson=%2Flesson%2Flessons%2Fcourse.yaml"));
  EXPECT_FALSE(said("kinelab:")) << "an error was printed";
}

/// `a` and `b` the same JSON, numbers within 1e-12 of each other relative to their size (at least
/// 1): what two builds of the same double arithmetic may differ by, an operation or two apart.
void expectSameJson(const nlohmann::json& a, const nlohmann::json& b, const std::string& where) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), 1e-12 * std::max(1.0, std::abs(y))) << where << ": page " << x << ", native " << y;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << where << ": page " << a << ", native " << b;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (it.key() == "elapsed_ms") continue;  // wall time
      ASSERT_TRUE(a.contains(it.key())) << where << "." << it.key();
      expectSameJson(a[it.key()], it.value(), where + "." + it.key());
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (std::size_t i = 0; i < a.size(); ++i) expectSameJson(a[i], b[i], where + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

/// The native command's JSON: the command line's words through the same dispatch as `kinelab`.
nlohmann::json nativeJson(const std::string& text) {
  std::ostringstream out, err;
  runCoreCommandText(text, out, err);
  return nlohmann::json::parse(out.str());
}

TEST(WebPage, SelfCheckEqualsTheNativeCommands) {
  ASSERT_TRUE(server().running());
  const std::vector<std::string> console = consoleLines(runChromium(server().url("?selftest"), "--dump-dom"));
  std::map<std::string, std::string> page;  // command -> its JSON line
  for (std::size_t i = 0; i + 1 < console.size(); ++i)
    if (console[i].rfind("selftest> ", 0) == 0) page[console[i].substr(10)] = console[i + 1];
  ASSERT_FALSE(console.empty());
  EXPECT_NE(std::find(console.begin(), console.end(), "selftest done"), console.end());
  std::istringstream list(readTextFile(KINELAB_SOURCE_DIR "/web/selftest-commands.txt"));
  int compared = 0;
  for (std::string text; std::getline(list, text);) {
    if (text.empty() || text[0] == '#') continue;
    SCOPED_TRACE(text);
    ASSERT_TRUE(page.count(text)) << "the page did not run it";
    expectSameJson(nlohmann::json::parse(page[text]), nativeJson(text), "");
    ++compared;
  }
  EXPECT_GE(compared, 10);
}

// web/gl_state_cache.js answers glGetIntegerv for the viewport, scissor box and blend state from
// what the page set: after a frame, each kept value must be what WebGL itself reports.
TEST(WebPage, KeptGlStateIsWebGlState) {
  ASSERT_TRUE(server().running());
  const std::vector<std::string> console = consoleLines(runChromium(server().url("?selftest"), "--dump-dom"));
  const auto line = std::find_if(console.begin(), console.end(),
                                 [](const std::string& l) { return l.rfind("gl state kept: ", 0) == 0; });
  ASSERT_NE(line, console.end()) << "the page did not compare its kept GL state";
  EXPECT_EQ(*line, "gl state kept: 8 values, as WebGL has them");
}

}  // namespace
}  // namespace kinelab::test
