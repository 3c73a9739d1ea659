// Draws any Scene into the bound framebuffer with OpenGL 3.3 core or OpenGL ES 3.0 (gl_flavour.hpp): lit meshes, wide
// lines, point sprites, translucent bodies far to near, then labels and the caption. Holds the GL objects that outlive
// a frame (programs, uploaded meshes and clouds); needs a current context throughout.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "glyph_atlas.hpp"

#include "scene.hpp"
#include "shader_program.hpp"

namespace kinelab {

class Renderer {
 public:
  /// Builds the shader programs from `shader_directory` for a current context of `flavour` (desktop
  /// OpenGL 3.3 core, or OpenGL ES 3.0 as WebGL2 is); throws ShaderError naming a file that is
  /// missing or does not compile, with the log, and std::runtime_error when no context is current.
  explicit Renderer(const std::string& shader_directory, GlFlavour flavour = kPlatformGlFlavour);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `scene` over the whole bound framebuffer of width x height pixels (clearing it first).
  void draw(const Scene& scene, int width, int height);

 private:
  struct GpuMesh;
  struct GpuCloud;
  struct GpuAtlas;
  const GpuMesh& upload(const std::shared_ptr<const TriangleMesh>& mesh);
  const GpuCloud& upload(const std::shared_ptr<const PointCloudData>& cloud);
  void dropExpired();
  void drawMeshes(const Scene& scene, const std::vector<const MeshInstance*>& instances);
  void drawLines(const Scene& scene, bool on_top, const Eigen::Vector2f& viewport);
  void drawPoints(const Scene& scene);
  void drawText(const Scene& scene, const Eigen::Matrix4f& view_projection, const Eigen::Vector2f& viewport);
  /// The font rasterised at this size (rounded to whole pixels), made and uploaded on first use.
  const GpuAtlas& atlasFor(float pixel_height);
  /// Draws `count` of the text pass's vertices (four a quad) with this atlas texture.
  void submitText(const void* text_vertices, std::size_t count, GLuint texture, const Eigen::Vector2f& viewport);

  GlFlavour flavour_;
  ShaderProgram mesh_program_;
  ShaderProgram line_program_;
  ShaderProgram point_program_;
  ShaderProgram text_program_;
  std::map<const void*, std::unique_ptr<GpuMesh>> meshes_;
  std::map<const void*, std::unique_ptr<GpuCloud>> clouds_;
  std::optional<std::string> font_file_;               ///< none: the built-in bitmap font
  std::map<int, std::unique_ptr<GpuAtlas>> atlases_;   ///< by pixel height
  GLuint stream_vao_ = 0, stream_vbo_ = 0;             ///< per-frame lines
  GLuint text_vao_ = 0, text_vbo_ = 0, text_ibo_ = 0;  ///< per-frame text
  Eigen::Matrix4f view_ = Eigen::Matrix4f::Identity(), projection_ = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye_ = Eigen::Vector3f::Zero();
};

}  // namespace kinelab
