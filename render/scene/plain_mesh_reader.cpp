// STL and OBJ into a TriangleMesh: sizes are checked against the file before anything is reserved.
#include "plain_mesh_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace kinelab {
namespace {

std::string lowerExtension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return extension;
}

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("mesh file " + path + ": cannot open it");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The unit normal of a triangle, zero for a degenerate one (Eigen's normalized() leaves a zero vector zero).
Eigen::Vector3f faceNormal(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  return (b - a).cross(c - a).normalized();
}

/// One STL facet: three corners of their own with the facet's normal (or the corners' where it is zero).
void addFacet(TriangleMesh& mesh, const Eigen::Vector3f& normal, const std::array<Eigen::Vector3f, 3>& corners) {
  const float length = normal.norm();
  const Eigen::Vector3f n = std::isfinite(length) && length > 0.0f ? Eigen::Vector3f(normal / length)
                                                                   : faceNormal(corners[0], corners[1], corners[2]);
  for (const Eigen::Vector3f& corner : corners) {
    mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
    mesh.positions.push_back(corner);
    mesh.normals.push_back(n);
  }
}

Eigen::Vector3f readFloats(const char* bytes) {
  float xyz[3];
  std::memcpy(xyz, bytes, sizeof xyz);  // little-endian IEEE floats, as on every target we build for
  return {xyz[0], xyz[1], xyz[2]};
}

constexpr std::size_t kStlHeader = 84, kStlFacet = 50;

TriangleMesh readBinaryStl(const std::string& bytes) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof count);
  TriangleMesh mesh;
  mesh.positions.reserve(3 * std::size_t{count});  // count was checked against the file's size
  for (std::size_t f = 0; f < count; ++f) {
    const char* facet = bytes.data() + kStlHeader + f * kStlFacet;
    // The normal may be anything: addFacet recomputes one that is not finite (corners are checked
    // for the whole mesh in readPlainMeshFile).
    addFacet(mesh, readFloats(facet), {readFloats(facet + 12), readFloats(facet + 24), readFloats(facet + 36)});
  }
  return mesh;
}

/// "facet normal nx ny nz / outer loop / vertex x y z (3) / endloop / endfacet", words only.
TriangleMesh readAsciiStl(const std::string& text, const std::string& path) {
  std::istringstream words(text);
  TriangleMesh mesh;
  std::string word;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  std::array<Eigen::Vector3f, 3> corners;
  int corner = 0;
  while (words >> word) {
    if (word == "normal" || word == "vertex") {
      Eigen::Vector3f v;
      if (!(words >> v.x() >> v.y() >> v.z()) || !v.allFinite())
        throw std::runtime_error("mesh file " + path + ": '" + word + "' without three finite numbers");
      if (word == "normal")
        normal = v, corner = 0;
      else if (corner < 3)
        corners[static_cast<std::size_t>(corner++)] = v;
      if (corner == 3) addFacet(mesh, normal, corners), corner = 4;  // a fourth vertex is a broken facet: ignored
    }
  }
  return mesh;
}

TriangleMesh readStl(const std::string& path) {
  const std::string bytes = readWholeFile(path);
  if (bytes.size() >= kStlHeader) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, sizeof count);
    if (bytes.size() == kStlHeader + std::uint64_t{count} * kStlFacet) return readBinaryStl(bytes);
  }
  if (bytes.rfind("solid", 0) == 0) return readAsciiStl(bytes, path);
  throw std::runtime_error("mesh file " + path +
                           ": neither binary STL (its size does not match its facet count) nor ASCII STL");
}

/// The index an OBJ face corner names (1-based, or negative counting back from the last), 0-based.
std::size_t objIndex(long value, std::size_t count, const std::string& where) {
  const long long index = value < 0 ? static_cast<long long>(count) + value : value - 1LL;
  if (value == 0 || index < 0 || index >= static_cast<long long>(count))
    throw std::runtime_error(where + ": index " + std::to_string(value) + " outside the " + std::to_string(count) +
                             " given");
  return static_cast<std::size_t>(index);
}

struct ObjCorner {
  std::size_t position = 0;
  std::optional<std::size_t> normal;
};

/// One whole integer, or an error naming the corner it came from.
long objNumber(const std::string& text, const std::string& token, const std::string& where) {
  long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::runtime_error(where + ": '" + token + "' is not a face corner");
  return value;
}

/// "v", "v/t", "v//n" or "v/t/n": the position and, where given, the normal.
ObjCorner parseObjCorner(const std::string& token, std::size_t positions, std::size_t normals,
                         const std::string& where) {
  std::array<std::string, 3> parts;  // position, texture coordinate, normal
  std::size_t part = 0;
  for (const char c : token) {
    if (c != '/')
      parts[part] += c;
    else if (++part == parts.size())
      throw std::runtime_error(where + ": '" + token + "' is not a face corner");
  }
  ObjCorner corner;
  corner.position = objIndex(objNumber(parts[0], token, where), positions, where);
  if (!parts[2].empty()) corner.normal = objIndex(objNumber(parts[2], token, where), normals, where);
  return corner;
}

/// A polygon's unit normal by Newell's method (any polygon, convex or not, planar or nearly); zero
/// for a degenerate one.
Eigen::Vector3f polygonNormal(const std::vector<Eigen::Vector3f>& positions, const std::vector<ObjCorner>& corners) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (std::size_t k = 0; k < corners.size(); ++k)
    sum += positions[corners[k].position].cross(positions[corners[(k + 1) % corners.size()].position]);
  return sum.normalized();
}

TriangleMesh readObj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("mesh file " + path + ": cannot open it");
  std::vector<Eigen::Vector3f> positions, normals;
  TriangleMesh mesh;
  // Corners without a normal get the mean of the unit normals of the polygons at their position (as
  // assimp's smooth normals do): summed per position here, given out once the file is read.
  std::vector<Eigen::Vector3f> position_normal_sum;
  std::vector<std::size_t> smoothed;  // mesh vertices whose normal is their position's sum
  std::vector<std::size_t> smoothed_position;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = "mesh file " + path + ":" + std::to_string(number);
    std::istringstream words(line);
    std::string kind;
    if (!(words >> kind) || kind[0] == '#') continue;
    if (kind == "v" || kind == "vn") {
      Eigen::Vector3f v;
      if (!(words >> v.x() >> v.y() >> v.z()) || !v.allFinite())
        throw std::runtime_error(where + ": '" + kind + "' without three finite numbers");
      (kind == "v" ? positions : normals).push_back(v);
    } else if (kind == "f") {
      std::vector<ObjCorner> corners;
      for (std::string token; words >> token;)
        corners.push_back(parseObjCorner(token, positions.size(), normals.size(), where));
      if (corners.size() < 3) throw std::runtime_error(where + ": a face needs three corners");
      const auto first = static_cast<std::uint32_t>(mesh.positions.size());
      const Eigen::Vector3f face_normal = polygonNormal(positions, corners);
      position_normal_sum.resize(positions.size(), Eigen::Vector3f::Zero());
      for (const ObjCorner& corner : corners) {
        if (!corner.normal) {
          position_normal_sum[corner.position] += face_normal;
          smoothed.push_back(mesh.positions.size());
          smoothed_position.push_back(corner.position);
        }
        mesh.positions.push_back(positions[corner.position]);
        mesh.normals.push_back(corner.normal ? normals[*corner.normal].normalized() : Eigen::Vector3f::Zero());
      }
      for (std::uint32_t k = 1; k + 1 < corners.size(); ++k)
        mesh.indices.insert(mesh.indices.end(), {first, first + k, first + k + 1});
    }
  }
  for (std::size_t k = 0; k < smoothed.size(); ++k)
    mesh.normals[smoothed[k]] = position_normal_sum[smoothed_position[k]].normalized();
  return mesh;
}

}  // namespace

bool isPlainMeshFile(const std::string& path) {
  const std::string extension = lowerExtension(path);
  return extension == ".stl" || extension == ".obj";
}

TriangleMesh readPlainMeshFile(const std::string& path) {
  const std::string extension = lowerExtension(path);
  if (extension != ".stl" && extension != ".obj")
    throw std::runtime_error("mesh file " + path +
                             ": the page reads STL and OBJ meshes only (convert it, or run Kinelab natively)");
  TriangleMesh mesh = extension == ".stl" ? readStl(path) : readObj(path);
  if (mesh.indices.empty()) throw std::runtime_error("mesh file " + path + ": no triangles in it");
  requireFiniteCorners(mesh, path);  // binary STL's floats (the text formats refuse them at their line)
  return mesh;
}

}  // namespace kinelab
