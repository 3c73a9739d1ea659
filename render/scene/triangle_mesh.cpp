// Triangle meshes: appending moved copies, flat triangles, and writing OBJ and STL files.
#include "triangle_mesh.hpp"

#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "atomic_file.hpp"

namespace kinelab {

void TriangleMesh::append(const TriangleMesh& other, const Eigen::Affine3f& transform) {
  const auto first = static_cast<std::uint32_t>(positions.size());
  const Eigen::Matrix3f normal_map = transform.linear().inverse().transpose();
  for (const Eigen::Vector3f& p : other.positions) positions.push_back(transform * p);
  for (const Eigen::Vector3f& n : other.normals) normals.push_back((normal_map * n).normalized());
  for (std::uint32_t i : other.indices) indices.push_back(first + i);
  colours.insert(colours.end(), other.colours.begin(), other.colours.end());
}

void TriangleMesh::addFlatTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
  const auto first = static_cast<std::uint32_t>(positions.size());
  for (const Eigen::Vector3f* p : {&a, &b, &c}) {
    positions.push_back(*p);
    normals.push_back(n);
  }
  for (std::uint32_t k = 0; k < 3; ++k) indices.push_back(first + k);
}

namespace {

void writeObjTo(std::ostream& out, const TriangleMesh& mesh, const std::string& comment) {
  out << "# " << comment << "\n";
  char line[128];
  for (const Eigen::Vector3f& p : mesh.positions) {
    std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", p.x(), p.y(), p.z());
    out << line;
  }
  for (const Eigen::Vector3f& n : mesh.normals) {
    std::snprintf(line, sizeof line, "vn %.5f %.5f %.5f\n", n.x(), n.y(), n.z());
    out << line;
  }
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    out << "f";
    for (std::size_t k = 0; k < 3; ++k) out << ' ' << mesh.indices[t + k] + 1 << "//" << mesh.indices[t + k] + 1;
    out << '\n';
  }
}

void writeStlTo(std::ostream& out, const TriangleMesh& mesh, const std::string& comment) {
  char header[80] = {};
  comment.copy(header, sizeof header - 1);
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(mesh.triangleCount());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f& a = mesh.positions[mesh.indices[t]];
    const Eigen::Vector3f& b = mesh.positions[mesh.indices[t + 1]];
    const Eigen::Vector3f& c = mesh.positions[mesh.indices[t + 2]];
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    for (const Eigen::Vector3f* v : {&n, &a, &b, &c}) out.write(reinterpret_cast<const char*>(v->data()), 12);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

}  // namespace

void requireFiniteCorners(const TriangleMesh& mesh, const std::string& path) {
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.positions[mesh.indices[i]].allFinite()) continue;
    throw std::runtime_error("mesh file " + path + ": triangle " + std::to_string(i / 3 + 1) + " of " +
                             std::to_string(mesh.triangleCount()) + ": corner " + std::to_string(i % 3 + 1) +
                             " is not three finite numbers");
  }
}

void writeObj(const TriangleMesh& mesh, const std::string& path, const std::string& comment) {
  writeFileAtomically(path, [&](std::ostream& out) { writeObjTo(out, mesh, comment); });
}

void writeStl(const TriangleMesh& mesh, const std::string& path, const std::string& comment) {
  writeFileAtomically(path, [&](std::ostream& out) { writeStlTo(out, mesh, comment); });
}

}  // namespace kinelab
