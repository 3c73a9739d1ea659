// The GL side on Mesa's software rasteriser through EGL: shader errors name the file and carry the
// compiler's log, the offscreen target rejects bad sizes, and a drawn scene lands where the camera says.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "egl_context.hpp"
#include "headless_platform.hpp"
#include "procedural_shapes.hpp"
#include "renderer.hpp"
#include "shader_program.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

HeadlessPlatform& platform() {
  static HeadlessPlatform instance(160, 90, 1);
  return instance;
}

std::string shaderCopyWith(const std::string& name, const std::string& broken_file, const std::string& text) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / name;
  std::filesystem::create_directories(folder);
  for (const auto& entry : std::filesystem::directory_iterator(shaderDirectory()))
    std::filesystem::copy_file(entry.path(), folder / entry.path().filename(),
                               std::filesystem::copy_options::overwrite_existing);
  if (text.empty())
    std::filesystem::remove(folder / broken_file);
  else
    std::ofstream(folder / broken_file) << text;
  return folder.string();
}

TEST(RenderGl, MissingShaderNamesTheFile) {
  platform();
  const std::string folder = shaderCopyWith("kinelab-shaders-missing", "point.frag", "");
  try {
    Renderer renderer(folder);
    FAIL() << "built without point.frag";
  } catch (const ShaderError& e) {
    EXPECT_CONTAINS(e.what(), "point.frag");
    EXPECT_CONTAINS(e.what(), "cannot open");
  }
}

TEST(RenderGl, ShaderCompileErrorCarriesTheLog) {
  platform();
  const std::string folder = shaderCopyWith("kinelab-shaders-broken", "mesh.frag",
                                            "// a comment\nout vec4 f;\nvoid main() { f = undefined_thing; }\n");
  try {
    Renderer renderer(folder);
    FAIL() << "built with a broken mesh.frag";
  } catch (const ShaderError& e) {
    EXPECT_CONTAINS(e.what(), "mesh.frag: compile failed (OpenGL 3.3 core)");
    EXPECT_CONTAINS(e.what(), "undefined_thing");  // Mesa's log names the identifier
    EXPECT_CONTAINS(e.what(), "0:3(") << "the file's own line number, after the preamble";
  }
}

/// Every program the renderer builds, as its files.
const std::vector<std::vector<std::string>> kPrograms{
    {"line.vert", "line.frag"}, {"mesh.vert", "mesh.frag"}, {"point.vert", "point.frag"}, {"text.vert", "text.frag"}};

TEST(RenderGl, EveryShaderBuildsForOpenGlEs3AsWebGl2Will) {
  // In a thread of its own: the ES context must not replace the desktop one the other tests use.
  std::string renderer, failures;
  std::thread([&] {
    try {
      const EglContext es(GlFlavour::Es30);
      const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
      renderer = version ? version : "?";
      for (const std::vector<std::string>& files : kPrograms) {
        try {
          ShaderProgram program(shaderDirectory(), files, GlFlavour::Es30);
        } catch (const ShaderError& e) {
          failures += std::string(e.what()) + "\n";
        }
      }
    } catch (const std::exception& e) {
      failures = e.what();
    }
  }).join();
  EXPECT_EQ(failures, "");
  EXPECT_CONTAINS(renderer, "OpenGL ES 3");
}

TEST(RenderGl, RendererWithoutAContextSaysSo) {
  // A fresh thread has no current context.
  std::string message;
  std::thread([&] {
    try {
      Renderer renderer(shaderDirectory());
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
  }).join();
  EXPECT_CONTAINS(message, "needs a current OpenGL context");
}

TEST(RenderGl, OffscreenTargetRejectsBadSizes) {
  platform();
  EXPECT_THROW(OffscreenTarget(0, 10, 1), std::runtime_error);
  EXPECT_THROW(OffscreenTarget(20000, 10, 1), std::runtime_error);
}

/// An empty scene on white, seen from the top in an orthographic view 1 m in half height.
Scene topViewOnWhite() {
  Scene scene;
  scene.camera.view = ViewKind::Top;
  scene.camera.projection = Projection::Orthographic;
  scene.camera.distance = 1.0 / std::tan(scene.camera.fov_y / 2);  // half height 1 m
  scene.background = Colour(1, 1, 1, 1);
  return scene;
}

TEST(RenderGl, SphereLandsWhereTheCameraPutsIt) {
  platform();
  Renderer renderer(shaderDirectory());
  Scene scene = topViewOnWhite();
  // A red ball at x = +0.5 m: in the top view, halfway between the centre and the right edge of a
  // 1 m half-height view at 16:9 (the right edge is at x = 16/9 m).
  Eigen::Affine3f T = Eigen::Affine3f::Identity();
  T.translate(Eigen::Vector3f(0.5f, 0.0f, 0.0f));
  T.scale(0.1f);
  scene.opaque.push_back({unitSphere(), T.matrix(), Colour(1, 0, 0, 1)});
  platform().beginFrame();
  renderer.draw(scene, 160, 90);
  platform().endFrame();
  const Image image = platform().capture();
  double sum_x = 0, sum_y = 0;
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.pixel(x, y)[1] < 128) {
        sum_x += x + 0.5;
        sum_y += y + 0.5;
        ++count;
      }
  ASSERT_GT(count, 10);
  const double expected_x = 80.0 + 0.5 / (16.0 / 9.0) * 80.0;
  EXPECT_NEAR(sum_x / count, expected_x, 1.0);
  EXPECT_NEAR(sum_y / count, 45.0, 1.0);
  // Its apparent radius is 0.1 m at 45 px per m.
  EXPECT_NEAR(std::sqrt(count / M_PI), 4.5, 0.6);
}

TEST(RenderGl, APictureOnItsOpaqueBackgroundStaysOpaque) {
  // The page's canvas is composited by its alpha: a translucent body or a label's halo that left
  // alpha below 1 showed the page's own background through the picture.
  platform();
  Renderer renderer(shaderDirectory());
  Scene scene = topViewOnWhite();
  Eigen::Affine3f T = Eigen::Affine3f::Identity();
  T.scale(0.5f);
  scene.translucent.push_back({unitSphere(), T.matrix(), Colour(0, 0, 1, 0.4f)});
  scene.labels.push_back({Eigen::Vector3f(0.2f, 0.2f, 0.0f), "P1", Colour(0, 0, 0, 1)});
  platform().beginFrame();
  renderer.draw(scene, 160, 90);
  // The drawn alpha itself: a captured Image is made opaque on reading.
  std::vector<std::uint8_t> rgba(160 * 90 * 4);
  glReadPixels(0, 0, 160, 90, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  platform().endFrame();
  int translucent = 0, blue = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    translucent += rgba[i + 3] != 255;
    blue += rgba[i + 2] > rgba[i] + 50;
  }
  EXPECT_GT(blue, 100) << "the translucent sphere was drawn";
  EXPECT_EQ(translucent, 0) << "pixels with alpha below 1";
}

}  // namespace
}  // namespace kinelab::test
