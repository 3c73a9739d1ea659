// An indexed triangle mesh on the CPU (positions, normals, indices): procedural bodies, meshes read
// by assimp, and the workspace surface all become one of these before the renderer uploads it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace kinelab {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  ///< m, in the mesh's own frame
  std::vector<Eigen::Vector3f> normals;    ///< unit, one per position
  std::vector<std::uint32_t> indices;      ///< three per triangle, counter-clockwise seen from outside
  /// RGBA per position, or empty: then the instance's colour paints the whole mesh.
  std::vector<std::array<std::uint8_t, 4>> colours;

  std::size_t triangleCount() const { return indices.size() / 3; }
  /// Appends `other` moved by `transform` (normals turned with it). Both have per-vertex colours or neither.
  void append(const TriangleMesh& other, const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
  /// Adds one flat triangle (its own three vertices, face normal).
  void addFlatTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c);
};

/// Throws std::runtime_error ("mesh file PATH: triangle 2 of 12: corner 3 is not three finite
/// numbers") when a triangle has a NaN or infinite corner, which would draw nothing useful, silently.
void requireFiniteCorners(const TriangleMesh& mesh, const std::string& path);

/// Writes the mesh as Wavefront OBJ (v, vn, f with v//vn), e.g. for the shipped mesh assets.
/// Throws std::runtime_error naming the file when it cannot be written.
void writeObj(const TriangleMesh& mesh, const std::string& path, const std::string& comment);

/// Writes the mesh as binary STL (facet normals from the triangles; `comment` in the 80-byte header).
void writeStl(const TriangleMesh& mesh, const std::string& path, const std::string& comment);

}  // namespace kinelab
