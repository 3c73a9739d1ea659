// The OpenGL renderer of a Scene: meshes, wide lines, point sprites, translucent bodies, labels.
#include "renderer.hpp"

#include "caption_layout.hpp"
#include "font_file.hpp"
#include "label_layout.hpp"

#include <algorithm>
#include <cstddef>
#include <iostream>
#include <mutex>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace kinelab {

struct Renderer::GpuMesh {
  std::weak_ptr<const TriangleMesh> source;
  GLuint vao = 0, buffers[4] = {0, 0, 0, 0};
  GLsizei index_count = 0;
  ~GpuMesh() {
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(4, buffers);
  }
};

struct Renderer::GpuCloud {
  std::weak_ptr<const PointCloudData> source;
  GLuint vao = 0, buffers[2] = {0, 0};
  GLsizei count = 0;
  ~GpuCloud() {
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(2, buffers);
  }
};

namespace {

template <typename T>
void uploadAttribute(GLuint buffer, const std::vector<T>& data, GLuint location, GLint components, GLenum type,
                     GLboolean normalised) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, type, normalised, sizeof(T), nullptr);
}

/// One line segment as line.vert's instance, streamed each frame: both ends with their colours,
/// and the width in pixels.
struct SegmentInstance {
  float a[3];
  std::uint8_t colour_a[4];
  float b[3];
  std::uint8_t colour_b[4];
  float width;
};

/// Every attribute advances once per instance; the four corners of a quad come from gl_VertexID.
void setSegmentLayout(GLuint vao, GLuint vbo) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  const auto attribute = [](GLuint location, GLint components, GLenum type, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, type, type == GL_UNSIGNED_BYTE ? GL_TRUE : GL_FALSE,
                          sizeof(SegmentInstance), reinterpret_cast<void*>(offset));
    glVertexAttribDivisor(location, 1);
  };
  attribute(0, 3, GL_FLOAT, offsetof(SegmentInstance, a));
  attribute(1, 4, GL_UNSIGNED_BYTE, offsetof(SegmentInstance, colour_a));
  attribute(2, 3, GL_FLOAT, offsetof(SegmentInstance, b));
  attribute(3, 4, GL_UNSIGNED_BYTE, offsetof(SegmentInstance, colour_b));
  attribute(4, 1, GL_FLOAT, offsetof(SegmentInstance, width));
}

void streamSegments(GLuint vbo, const std::vector<SegmentInstance>& segments) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(segments.size() * sizeof(SegmentInstance)), segments.data(),
               GL_STREAM_DRAW);
}

/// A colour as the four normalised bytes the streamed vertices carry.
void colourBytes(const Colour& c, std::uint8_t (&rgba)[4]) {
  for (int k = 0; k < 4; ++k) rgba[k] = static_cast<std::uint8_t>(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f);
}

/// The segment from point i to point j of `set`, in its colours (one for all, or one per point).
SegmentInstance segmentOf(const LineSet& set, std::size_t i, std::size_t j, float pixel_scale) {
  const bool per_point = set.colours.size() == set.points.size();
  SegmentInstance s{{set.points[i].x(), set.points[i].y(), set.points[i].z()},
                    {},
                    {set.points[j].x(), set.points[j].y(), set.points[j].z()},
                    {},
                    set.width_px * pixel_scale};
  colourBytes(per_point ? set.colours[i] : set.colours[0], s.colour_a);
  colourBytes(per_point ? set.colours[j] : set.colours[0], s.colour_b);
  return s;
}

}  // namespace

namespace {

/// Without a current context every GL call is a silent no-op (glvnd): say so before anything else.
const std::string& requireContext(const std::string& shader_directory) {
  if (!glGetString(GL_VERSION))
    throw std::runtime_error("the renderer needs a current OpenGL context (none is current)");
  return shader_directory;
}

}  // namespace

Renderer::Renderer(const std::string& shader_directory, GlFlavour flavour)
    : flavour_(flavour),
      mesh_program_(requireContext(shader_directory), {"mesh.vert", "mesh.frag"}, flavour),
      line_program_(shader_directory, {"line.vert", "line.frag"}, flavour),
      point_program_(shader_directory, {"point.vert", "point.frag"}, flavour),
      text_program_(shader_directory, {"text.vert", "text.frag"}, flavour),
      font_file_(findFontFile()) {
  glGenVertexArrays(1, &stream_vao_);
  glGenBuffers(1, &stream_vbo_);
  glGenVertexArrays(1, &text_vao_);
  glGenBuffers(1, &text_vbo_);
  glGenBuffers(1, &text_ibo_);
  static std::once_flag said;  // one notice per process, however many renderers it makes
  std::call_once(said, [] {
    if (const std::string notice = fontFallbackNotice(); !notice.empty()) std::cerr << "kinelab: " << notice << "\n";
  });
}

Renderer::~Renderer() {
  meshes_.clear();
  clouds_.clear();
  atlases_.clear();
  glDeleteVertexArrays(1, &stream_vao_);
  glDeleteBuffers(1, &stream_vbo_);
  glDeleteVertexArrays(1, &text_vao_);
  glDeleteBuffers(1, &text_vbo_);
  glDeleteBuffers(1, &text_ibo_);
}

const Renderer::GpuMesh& Renderer::upload(const std::shared_ptr<const TriangleMesh>& mesh) {
  auto& slot = meshes_[mesh.get()];
  if (slot && slot->source.lock() == mesh) return *slot;
  slot = std::make_unique<GpuMesh>();
  slot->source = mesh;
  glGenVertexArrays(1, &slot->vao);
  glGenBuffers(4, slot->buffers);
  glBindVertexArray(slot->vao);
  uploadAttribute(slot->buffers[0], mesh->positions, 0, 3, GL_FLOAT, GL_FALSE);
  uploadAttribute(slot->buffers[1], mesh->normals, 1, 3, GL_FLOAT, GL_FALSE);
  if (!mesh->colours.empty()) uploadAttribute(slot->buffers[2], mesh->colours, 2, 4, GL_UNSIGNED_BYTE, GL_TRUE);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, slot->buffers[3]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh->indices.size() * sizeof(std::uint32_t)),
               mesh->indices.data(), GL_STATIC_DRAW);
  slot->index_count = static_cast<GLsizei>(mesh->indices.size());
  glBindVertexArray(0);
  return *slot;
}

const Renderer::GpuCloud& Renderer::upload(const std::shared_ptr<const PointCloudData>& cloud) {
  auto& slot = clouds_[cloud.get()];
  if (slot && slot->source.lock() == cloud) return *slot;
  slot = std::make_unique<GpuCloud>();
  slot->source = cloud;
  glGenVertexArrays(1, &slot->vao);
  glGenBuffers(2, slot->buffers);
  glBindVertexArray(slot->vao);
  uploadAttribute(slot->buffers[0], cloud->positions, 0, 3, GL_FLOAT, GL_FALSE);
  uploadAttribute(slot->buffers[1], cloud->colours, 1, 4, GL_UNSIGNED_BYTE, GL_TRUE);
  slot->count = static_cast<GLsizei>(cloud->positions.size());
  glBindVertexArray(0);
  return *slot;
}

void Renderer::dropExpired() {
  std::erase_if(meshes_, [](const auto& entry) { return entry.second->source.expired(); });
  std::erase_if(clouds_, [](const auto& entry) { return entry.second->source.expired(); });
}

void Renderer::drawMeshes(const Scene& scene, const std::vector<const MeshInstance*>& instances) {
  (void)scene;
  mesh_program_.use();
  mesh_program_.set("view", view_);
  mesh_program_.set("projection", projection_);
  mesh_program_.set("eye", eye_);
  for (const MeshInstance* instance : instances) {
    if (!instance->mesh || instance->mesh->indices.empty()) continue;
    const GpuMesh& gpu = upload(instance->mesh);
    mesh_program_.set("world_T_mesh", instance->world_T_mesh);
    const Eigen::Matrix3f normal_matrix = instance->world_T_mesh.topLeftCorner<3, 3>().inverse().transpose();
    mesh_program_.set("normal_matrix", normal_matrix);
    mesh_program_.set("colour", instance->colour);
    glBindVertexArray(gpu.vao);
    if (instance->mesh->colours.empty()) glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
}

void Renderer::drawLines(const Scene& scene, bool on_top, const Eigen::Vector2f& viewport) {
  std::vector<SegmentInstance> segments;  // in the scene's order, which is the order they are drawn in
  for (const LineSet& set : scene.lines) {
    if (set.on_top != on_top || set.points.size() < 2 || set.colours.empty()) continue;
    const std::size_t step = set.strip ? 1 : 2;  // a strip joins each point to the next; a list pairs them
    for (std::size_t i = 0; i + 1 < set.points.size(); i += step)
      segments.push_back(segmentOf(set, i, i + 1, scene.pixel_scale));
  }
  if (segments.empty()) return;
  streamSegments(stream_vbo_, segments);
  setSegmentLayout(stream_vao_, stream_vbo_);
  line_program_.use();
  line_program_.set("view", view_);
  line_program_.set("projection", projection_);
  line_program_.set("viewport", viewport);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(segments.size()));
  glBindVertexArray(0);
}

void Renderer::drawPoints(const Scene& scene) {
  if (scene.points.empty()) return;
  point_program_.use();
  point_program_.set("view", view_);
  point_program_.set("projection", projection_);
  for (const PointSet& set : scene.points) {
    if (!set.data || set.data->positions.empty()) continue;
    const GpuCloud& gpu = upload(set.data);
    point_program_.set("point_size", set.size_px * scene.pixel_scale);
    point_program_.set("opacity", set.opacity);
    // Translucent points test depth (the arm in front hides them) but write none, so that they
    // blend over each other and over the arm behind them instead of hiding it.
    if (set.opacity < 1.0f) glDepthMask(GL_FALSE);
    glBindVertexArray(gpu.vao);
    glDrawArrays(GL_POINTS, 0, gpu.count);
    glDepthMask(GL_TRUE);
  }
  glBindVertexArray(0);
}

namespace {

/// Text, leader lines and the caption's panel, streamed each frame: a negative u marks a solid quad.
struct TextVertex {
  float x, y, u, v;
  std::uint8_t rgba[4];
};

class TextQuads {
 public:
  void glyphs(const std::vector<GlyphQuad>& quads, const Colour& colour,
              const Eigen::Vector2f& shift = Eigen::Vector2f::Zero()) {
    for (const GlyphQuad& q : quads) add(q.screen_min + shift, q.screen_max + shift, q.uv_min, q.uv_max, colour);
  }
  void solid(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi, const Colour& colour) {
    add(lo, hi, Eigen::Vector2f::Constant(-1.0f), Eigen::Vector2f::Constant(-1.0f), colour);
  }
  /// A line `width` px wide from a to b, as one quad.
  void line(const Eigen::Vector2f& a, const Eigen::Vector2f& b, float width, const Colour& colour) {
    const Eigen::Vector2f along = (b - a).normalized(), side = 0.5f * width * Eigen::Vector2f(-along.y(), along.x());
    const Eigen::Vector2f corners[4] = {a - side, b - side, b + side, a + side};
    for (const Eigen::Vector2f& p : corners) vertices_.push_back(vertex(p, Eigen::Vector2f(-1, -1), colour));
  }
  const std::vector<TextVertex>& vertices() const { return vertices_; }

 private:
  static TextVertex vertex(const Eigen::Vector2f& p, const Eigen::Vector2f& uv, const Colour& c) {
    TextVertex v{p.x(), p.y(), uv.x(), uv.y(), {}};
    colourBytes(c, v.rgba);
    return v;
  }
  void add(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi, const Eigen::Vector2f& uv_lo,
           const Eigen::Vector2f& uv_hi, const Colour& c) {
    vertices_.push_back(vertex(lo, uv_lo, c));
    vertices_.push_back(vertex(Eigen::Vector2f(hi.x(), lo.y()), Eigen::Vector2f(uv_hi.x(), uv_lo.y()), c));
    vertices_.push_back(vertex(hi, uv_hi, c));
    vertices_.push_back(vertex(Eigen::Vector2f(lo.x(), hi.y()), Eigen::Vector2f(uv_lo.x(), uv_hi.y()), c));
  }
  std::vector<TextVertex> vertices_;
};

/// Glyphs with a light halo (four offsets underneath), so text reads over dark bodies too.
void haloText(TextQuads& out, const GlyphAtlas& atlas, const std::string& text, const Eigen::Vector2f& top_left,
              const Colour& colour) {
  std::vector<GlyphQuad> quads;
  atlas.layout(text, top_left, quads);
  const float d = std::max(1.0f, std::round(atlas.pixelHeight() / 16.0f));
  for (const Eigen::Vector2f& shift :
       {Eigen::Vector2f(-d, 0), Eigen::Vector2f(d, 0), Eigen::Vector2f(0, -d), Eigen::Vector2f(0, d)})
    out.glyphs(quads, Colour(1.0f, 1.0f, 1.0f, 0.85f), shift);
  out.glyphs(quads, colour);
}

}  // namespace

struct Renderer::GpuAtlas {
  GlyphAtlas atlas;
  GLuint texture = 0;
  ~GpuAtlas() { glDeleteTextures(1, &texture); }
};

const Renderer::GpuAtlas& Renderer::atlasFor(float pixel_height) {
  const int px = std::clamp(static_cast<int>(std::lround(pixel_height)), 6, 160);
  std::unique_ptr<GpuAtlas>& slot = atlases_[px];
  if (slot) return *slot;
  slot = std::make_unique<GpuAtlas>(GpuAtlas{font_file_ ? GlyphAtlas::fromFontFile(*font_file_, static_cast<float>(px))
                                                        : GlyphAtlas::builtIn(static_cast<float>(px))});
  glGenTextures(1, &slot->texture);
  glBindTexture(GL_TEXTURE_2D, slot->texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, slot->atlas.width(), slot->atlas.height(), 0, GL_RED, GL_UNSIGNED_BYTE,
               slot->atlas.coverage().data());
  // Glyphs are placed on whole pixels at their rasterised size: nearest sampling keeps them crisp.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return *slot;
}

void Renderer::drawText(const Scene& scene, const Eigen::Matrix4f& view_projection, const Eigen::Vector2f& viewport) {
  std::vector<ScreenBox> obstacles;
  if (!scene.caption.empty()) {
    TextQuads quads;
    const GpuAtlas& caption_font = atlasFor(captionPixels(scene.caption_px, scene.caption.size(), viewport.y()));
    const GlyphAtlas& font = caption_font.atlas;
    const CaptionLayout caption = layoutCaption(scene.caption, font, viewport, scene.caption_corner);
    quads.solid(caption.lo, caption.hi, scene.caption_panel);  // keeps the caption legible over the cloud
    obstacles.push_back({caption.lo, caption.hi});
    for (std::size_t line = 0; line < caption.lines.size(); ++line) {
      std::vector<GlyphQuad> glyphs;
      font.layout(caption.lines[line], caption.line_boxes[line], glyphs);
      quads.glyphs(glyphs, scene.caption_colour);
    }
    submitText(quads.vertices().data(), quads.vertices().size(), caption_font.texture, viewport);
  }
  TextQuads quads;
  const GpuAtlas& label_font = atlasFor(scene.label_px);
  const GlyphAtlas& font = label_font.atlas;
  std::vector<const Label*> shown;
  std::vector<Eigen::Vector2f> anchors, sizes;
  for (const Label& label : scene.labels) {
    const Eigen::Vector4f clip = view_projection * label.position.homogeneous();
    if (clip.w() <= 1e-6f) continue;
    const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
    if (ndc.cwiseAbs().maxCoeff() > 1.0f) continue;
    shown.push_back(&label);
    anchors.emplace_back((ndc.x() + 1.0f) / 2.0f * viewport.x(), (1.0f - ndc.y()) / 2.0f * viewport.y());
    sizes.emplace_back(font.textWidth(label.text), font.lineHeight());
  }
  const float gap = std::max(2.0f, std::round(font.pixelHeight() / 4.0f));
  const std::vector<PlacedLabel> placed = placeLabels(anchors, sizes, viewport, gap, obstacles);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i].leader) continue;
    const Eigen::Vector2f nearest = anchors[i].cwiseMax(placed[i].box.min).cwiseMin(placed[i].box.max);
    if ((nearest - anchors[i]).norm() > 1.0f)
      quads.line(anchors[i], nearest, std::max(1.0f, font.pixelHeight() / 12.0f), shown[i]->colour);
  }
  for (std::size_t i = 0; i < placed.size(); ++i)
    haloText(quads, font, shown[i]->text, placed[i].box.min, shown[i]->colour);
  submitText(quads.vertices().data(), quads.vertices().size(), label_font.texture, viewport);
}

void Renderer::submitText(const void* text_vertices, std::size_t count, GLuint texture,
                          const Eigen::Vector2f& viewport) {
  if (count == 0) return;
  std::vector<std::uint32_t> indices;
  indices.reserve(count / 4 * 6);
  for (std::uint32_t q = 0; q < count / 4; ++q)
    indices.insert(indices.end(), {4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3});
  glBindVertexArray(text_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, text_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(TextVertex)), text_vertices, GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(TextVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(TextVertex),
                        reinterpret_cast<void*>(offsetof(TextVertex, rgba)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, text_ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STREAM_DRAW);
  text_program_.use();
  text_program_.set("viewport", viewport);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindVertexArray(0);
}

void Renderer::draw(const Scene& scene, int width, int height) {
  dropExpired();
  const double aspect = static_cast<double>(width) / std::max(height, 1);
  view_ = viewMatrix(scene.camera);
  projection_ = projectionMatrix(scene.camera, aspect, scene.scene_radius);
  eye_ = cameraPose(scene.camera).eye.cast<float>();
  const Eigen::Vector2f viewport(static_cast<float>(width), static_cast<float>(height));

  glViewport(0, 0, width, height);
  glClearColor(scene.background[0], scene.background[1], scene.background[2], scene.background[3]);
  glClearDepthf(1.0f);  // the float forms: ES has no others, desktop has them since 4.1 (ARB_ES2_compatibility)
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // One blend and depth state for every pass, as far as it goes: llvmpipe compiles a shader
  // variant per state combination on first use, and each costs ~10-20 ms of the first frame.
  // Blending an opaque fragment (alpha 1) leaves exactly its colour. The alpha adds up as
  // "over" does (a + (1 - a) a_dst), so a picture on its opaque background stays opaque: the page's
  // canvas is composited by its alpha, and a label's halo or a translucent body left the page's
  // own background showing through it.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
#ifndef __EMSCRIPTEN__  // the ES header has no such switch: point sizes are always on there
  if (flavour_ == GlFlavour::DesktopCore33) glEnable(GL_PROGRAM_POINT_SIZE);
#endif

  std::vector<const MeshInstance*> opaque;
  for (const MeshInstance& m : scene.opaque) opaque.push_back(&m);
  drawMeshes(scene, opaque);
  drawPoints(scene);
  drawLines(scene, false, viewport);

  // Translucent bodies far to near, front faces only, not writing depth.
  std::vector<const MeshInstance*> translucent;
  for (const MeshInstance& m : scene.translucent) translucent.push_back(&m);
  auto depth = [&](const MeshInstance* m) { return (m->world_T_mesh.block<3, 1>(0, 3) - eye_).squaredNorm(); };
  std::stable_sort(translucent.begin(), translucent.end(), [&](auto* a, auto* b) { return depth(a) > depth(b); });
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  drawMeshes(scene, translucent);
  glDisable(GL_CULL_FACE);

  // Over everything: a depth range of [0, 0] puts these at the near plane, where LEQUAL passes.
  glDepthRangef(0.0f, 0.0f);
  drawLines(scene, true, viewport);
  drawText(scene, projection_ * view_, viewport);
  glDepthRangef(0.0f, 1.0f);
  glDepthMask(GL_TRUE);
}

}  // namespace kinelab
