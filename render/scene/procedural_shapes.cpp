// Procedural unit shapes and the rounded bar of the shipped SCARA meshes.
#include "procedural_shapes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace kinelab {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

void requireAtLeast(int value, int minimum, const char* what) {
  if (value < minimum) throw std::invalid_argument(std::string(what) + " must be at least " + std::to_string(minimum));
}

/// A closed prism over a convex outline in the x-y plane (counter-clockwise), z from 0 to height:
/// smooth side normals from `outline_normals`, flat caps.
TriangleMesh extrudeOutline(const std::vector<Eigen::Vector2f>& outline,
                            const std::vector<Eigen::Vector2f>& outline_normals, float height) {
  TriangleMesh mesh;
  const auto n = static_cast<std::uint32_t>(outline.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    const Eigen::Vector3f normal(outline_normals[i].x(), outline_normals[i].y(), 0.0f);
    mesh.positions.emplace_back(outline[i].x(), outline[i].y(), 0.0f);
    mesh.positions.emplace_back(outline[i].x(), outline[i].y(), height);
    mesh.normals.push_back(normal);
    mesh.normals.push_back(normal);
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    mesh.indices.insert(mesh.indices.end(), {2 * i, 2 * j, 2 * j + 1, 2 * i, 2 * j + 1, 2 * i + 1});
  }
  for (float z : {0.0f, height}) {
    const float nz = z > 0.0f ? 1.0f : -1.0f;
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (const Eigen::Vector2f& p : outline) {
      mesh.positions.emplace_back(p.x(), p.y(), z);
      mesh.normals.emplace_back(0.0f, 0.0f, nz);
    }
    for (std::uint32_t i = 1; i + 1 < n; ++i) {
      if (nz > 0)
        mesh.indices.insert(mesh.indices.end(), {first, first + i, first + i + 1});
      else
        mesh.indices.insert(mesh.indices.end(), {first, first + i + 1, first + i});
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh makeCylinder(int segments) {
  requireAtLeast(segments, 3, "cylinder segments");
  std::vector<Eigen::Vector2f> outline, normals;
  for (int i = 0; i < segments; ++i) {
    const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    outline.emplace_back(std::cos(a), std::sin(a));
    normals.push_back(outline.back());
  }
  return extrudeOutline(outline, normals, 1.0f);
}

TriangleMesh makeBox() {
  TriangleMesh mesh;
  // Each face flat: four corners of the unit square at x,y = +-0.5, z in [0, 1].
  const Eigen::Vector3f lo(-0.5f, -0.5f, 0.0f), hi(0.5f, 0.5f, 1.0f);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto corner = [&](float su, float sv) {
        Eigen::Vector3f p;
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = su > 0 ? hi[u] : lo[u];
        p[v] = sv > 0 ? hi[v] : lo[v];
        return p;
      };
      const Eigen::Vector3f a = corner(-1, -1), b = corner(1, -1), c = corner(1, 1), d = corner(-1, 1);
      // (u, v, axis) is right-handed: counter-clockwise in u-v faces +axis.
      if (side) {
        mesh.addFlatTriangle(a, b, c);
        mesh.addFlatTriangle(a, c, d);
      } else {
        mesh.addFlatTriangle(a, c, b);
        mesh.addFlatTriangle(a, d, c);
      }
    }
  }
  return mesh;
}

TriangleMesh makeSphere(int rings, int segments) {
  requireAtLeast(rings, 2, "sphere rings");
  requireAtLeast(segments, 3, "sphere segments");
  TriangleMesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const float polar = std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float azimuth = kTwoPi * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f p(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                              std::cos(polar));
      mesh.positions.push_back(p);
      mesh.normals.push_back(p);
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r) {
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
      const std::uint32_t a = r * stride + s, b = a + stride;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return mesh;
}

TriangleMesh makeRoundedBar(float length, float radius, float height, int segments_per_end) {
  requireAtLeast(segments_per_end, 2, "rounded bar segments");
  if (!(radius > 0.0f) || !(height > 0.0f) || !(length >= 0.0f))
    throw std::invalid_argument("rounded bar needs length >= 0, radius > 0 and height > 0");
  std::vector<Eigen::Vector2f> outline, normals;
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector2f centre(end == 0 ? length : 0.0f, 0.0f);
    for (int i = 0; i <= segments_per_end; ++i) {
      // The far end's half circle from -90 to 90 deg, then the near end's from 90 to 270.
      const float a = std::numbers::pi_v<float> *
                      (static_cast<float>(i) / static_cast<float>(segments_per_end) + static_cast<float>(end) - 0.5f);
      const Eigen::Vector2f n(std::cos(a), std::sin(a));
      outline.push_back(centre + radius * n);
      normals.push_back(n);
    }
  }
  return extrudeOutline(outline, normals, height);
}

const std::shared_ptr<const TriangleMesh>& unitCylinder() {
  static const auto mesh = std::make_shared<const TriangleMesh>(makeCylinder(32));
  return mesh;
}
const std::shared_ptr<const TriangleMesh>& unitBox() {
  static const auto mesh = std::make_shared<const TriangleMesh>(makeBox());
  return mesh;
}
const std::shared_ptr<const TriangleMesh>& markerSphere() {
  static const auto mesh = std::make_shared<const TriangleMesh>(makeSphere(10, 20));
  return mesh;
}
const std::shared_ptr<const TriangleMesh>& unitSphere() {
  static const auto mesh = std::make_shared<const TriangleMesh>(makeSphere(24, 48));
  return mesh;
}

}  // namespace kinelab
