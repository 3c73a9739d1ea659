// The OpenGL renderer of a Scene: meshes, wide lines, point sprites, translucent bodies, labels.
#include "renderer.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <stb_easy_font.h>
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

/// Line and text vertices streamed each frame.
struct StreamVertex {
  float x, y, z;
  std::uint8_t rgba[4];
};
static_assert(sizeof(StreamVertex) == 16, "stb_easy_font's vertex layout");

void setStreamLayout(GLuint vao, GLuint vbo, GLint position_components) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, position_components, GL_FLOAT, GL_FALSE, sizeof(StreamVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(StreamVertex), reinterpret_cast<void*>(12));
}

void streamVertices(GLuint vbo, const std::vector<StreamVertex>& vertices) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(StreamVertex)), vertices.data(),
               GL_STREAM_DRAW);
}

StreamVertex streamVertex(const Eigen::Vector3f& p, const Colour& c) {
  StreamVertex v{p.x(), p.y(), p.z(), {}};
  for (int k = 0; k < 4; ++k) v.rgba[k] = static_cast<std::uint8_t>(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f);
  return v;
}

}  // namespace

namespace {

/// Without a current context every GL call is a silent no-op (glvnd): say so before anything else.
const std::string& requireContext(const std::string& shader_directory) {
  if (!glGetString(GL_VERSION)) throw std::runtime_error("the renderer needs a current OpenGL context (none is current)");
  return shader_directory;
}

}  // namespace

Renderer::Renderer(const std::string& shader_directory)
    : mesh_program_(requireContext(shader_directory), {"mesh.vert", "mesh.frag"}),
      line_program_(shader_directory, {"line.vert", "line.geom", "line.frag"}),
      point_program_(shader_directory, {"point.vert", "point.frag"}),
      text_program_(shader_directory, {"text.vert", "text.frag"}) {
  glGenVertexArrays(1, &stream_vao_);
  glGenBuffers(1, &stream_vbo_);
  glGenBuffers(1, &text_ibo_);
}

Renderer::~Renderer() {
  meshes_.clear();
  clouds_.clear();
  glDeleteVertexArrays(1, &stream_vao_);
  glDeleteBuffers(1, &stream_vbo_);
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
  std::vector<StreamVertex> vertices;
  struct Batch {
    GLint first;
    GLsizei count;
    GLenum mode;
    float width;
  };
  std::vector<Batch> batches;
  for (const LineSet& set : scene.lines) {
    if (set.on_top != on_top || set.points.size() < 2 || set.colours.empty()) continue;
    const auto first = static_cast<GLint>(vertices.size());
    for (std::size_t i = 0; i < set.points.size(); ++i)
      vertices.push_back(streamVertex(set.points[i], set.colours.size() == set.points.size() ? set.colours[i] : set.colours[0]));
    batches.push_back({first, static_cast<GLsizei>(set.points.size()), set.strip ? GLenum(GL_LINE_STRIP) : GLenum(GL_LINES),
                       set.width_px});
  }
  if (batches.empty()) return;
  streamVertices(stream_vbo_, vertices);
  setStreamLayout(stream_vao_, stream_vbo_, 3);
  line_program_.use();
  line_program_.set("view", view_);
  line_program_.set("projection", projection_);
  line_program_.set("viewport", viewport);
  for (const Batch& batch : batches) {
    line_program_.set("width", batch.width);
    glDrawArrays(batch.mode, batch.first, batch.count);
  }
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
    point_program_.set("point_size", set.size_px);
    glBindVertexArray(gpu.vao);
    glDrawArrays(GL_POINTS, 0, gpu.count);
  }
  glBindVertexArray(0);
}

void Renderer::drawText(const Scene& scene, const Eigen::Matrix4f& view_projection, const Eigen::Vector2f& viewport) {
  // stb_easy_font draws 7 px high glyphs: twice that reads on a projector at 720p, three times at 1080p.
  const float kScale = std::max(1.0f, std::floor(viewport.y() / 330.0f));
  const float line_height = 10.0f * kScale;
  std::vector<StreamVertex> vertices;
  std::vector<char> buffer;
  auto addText = [&](float x, float y, const std::string& text, const Colour& colour) {
    buffer.resize(text.size() * 300 + 64);  // stb_easy_font needs about 270 bytes per character
    char* text_ptr = const_cast<char*>(text.c_str());
    unsigned char rgba[4] = {0, 0, 0, 0};
    const int quads = stb_easy_font_print(0, 0, text_ptr, rgba, buffer.data(), static_cast<int>(buffer.size()));
    const auto* quad_vertices = reinterpret_cast<const StreamVertex*>(buffer.data());
    // A light halo first (four offsets), so labels read over dark bodies too.
    const Colour halo(1.0f, 1.0f, 1.0f, 0.85f);
    const float offsets[5][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}, {0, 0}};
    for (int pass = 0; pass < 5; ++pass) {
      const Colour& c = pass < 4 ? halo : colour;
      for (int v = 0; v < quads * 4; ++v) {
        StreamVertex out = streamVertex(Eigen::Vector3f(x + kScale * quad_vertices[v].x + offsets[pass][0],
                                                        y + kScale * quad_vertices[v].y + offsets[pass][1], 0.0f),
                                        c);
        vertices.push_back(out);
      }
    }
  };
  for (const Label& label : scene.labels) {
    const Eigen::Vector4f clip = view_projection * label.position.homogeneous();
    if (clip.w() <= 1e-6f) continue;
    const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
    if (ndc.cwiseAbs().maxCoeff() > 1.0f) continue;
    const float x = (ndc.x() + 1.0f) / 2.0f * viewport.x() + 6.0f;
    const float y = (1.0f - ndc.y()) / 2.0f * viewport.y() - 6.0f;
    addText(std::round(x), std::round(y), label.text, label.colour);
  }
  if (!scene.caption.empty()) {
    // A pale panel behind the caption keeps it legible over the cloud.
    int widest = 0;
    for (const std::string& line : scene.caption)
      widest = std::max(widest, stb_easy_font_width(const_cast<char*>(line.c_str())));
    const float right = 12.0f + kScale * static_cast<float>(widest) + 8.0f;
    const float bottom = 12.0f + line_height * static_cast<float>(scene.caption.size()) + 4.0f;
    const Colour panel(1.0f, 1.0f, 1.0f, 0.75f);
    for (const Eigen::Vector2f& corner : {Eigen::Vector2f(4, 4), Eigen::Vector2f(right, 4), Eigen::Vector2f(right, bottom),
                                          Eigen::Vector2f(4, bottom)})
      vertices.push_back(streamVertex(Eigen::Vector3f(corner.x(), corner.y(), 0.0f), panel));
  }
  for (std::size_t line = 0; line < scene.caption.size(); ++line)
    addText(12.0f, 12.0f + line_height * static_cast<float>(line), scene.caption[line], Colour(0.1f, 0.1f, 0.1f, 1.0f));
  if (vertices.empty()) return;
  std::vector<std::uint32_t> indices;
  indices.reserve(vertices.size() / 4 * 6);
  for (std::uint32_t q = 0; q < vertices.size() / 4; ++q)
    indices.insert(indices.end(), {4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3});
  streamVertices(stream_vbo_, vertices);
  setStreamLayout(stream_vao_, stream_vbo_, 2);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, text_ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STREAM_DRAW);
  text_program_.use();
  text_program_.set("viewport", viewport);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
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
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // One blend and depth state for every pass, as far as it goes: llvmpipe compiles a shader
  // variant per state combination on first use, and each costs ~10-20 ms of the first frame.
  // Blending an opaque fragment (alpha 1) leaves exactly its colour.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glEnable(GL_PROGRAM_POINT_SIZE);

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
  glDepthRange(0.0, 0.0);
  drawLines(scene, true, viewport);
  drawText(scene, projection_ * view_, viewport);
  glDepthRange(0.0, 1.0);
  glDepthMask(GL_TRUE);
}

}  // namespace kinelab
