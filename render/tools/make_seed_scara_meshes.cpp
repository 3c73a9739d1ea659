// Writes the seed SCARA's mesh set (assets/meshes/seed-scara/) from procedural shapes, each in
// its link's D-H frame as assets/robots/seed-scara.yaml places it. Run it after changing a shape:
//   build/kinelab-make-seed-scara-meshes assets/meshes/seed-scara
// The files are committed; the app only reads them (through assimp), like any robot's meshes.
#include <cstdio>
#include <exception>
#include <string>

#include "procedural_shapes.hpp"
#include "triangle_mesh.hpp"

namespace {

using kinelab::TriangleMesh;

Eigen::Affine3f at(float x, float y, float z, float sx = 1, float sy = 1, float sz = 1) {
  Eigen::Affine3f T = Eigen::Affine3f::Identity();
  T.translate(Eigen::Vector3f(x, y, z));
  T.scale(Eigen::Vector3f(sx, sy, sz));
  return T;
}

// Frame 0 at the shoulder axis, z up; the arm moves in the plane z = 0 (d0 = 0, ERRATA 1).
TriangleMesh base() {
  TriangleMesh mesh;
  const TriangleMesh cylinder = kinelab::makeCylinder(48);
  mesh.append(cylinder, at(0, 0, -0.16f, 0.17f, 0.17f, 0.03f));   // foot plate
  mesh.append(cylinder, at(0, 0, -0.13f, 0.09f, 0.09f, 0.095f));  // column up to just under link 1
  return mesh;
}

// Frame 1 sits at the elbow with x along link 1: the link spans x in [-a1, 0].
TriangleMesh link1() {
  TriangleMesh mesh = kinelab::makeRoundedBar(0.5f, 0.075f, 0.05f, 16);
  TriangleMesh placed;
  placed.append(mesh, at(-0.5f, 0, -0.03f));
  placed.append(kinelab::makeCylinder(32), at(0, 0, 0.02f, 0.05f, 0.05f, 0.015f));  // elbow bearing cap
  return placed;
}

// Frame 2 at the end of link 2 (the quill axis), x along link 2; the link rides above link 1.
TriangleMesh link2() {
  TriangleMesh placed;
  placed.append(kinelab::makeRoundedBar(0.5f, 0.06f, 0.045f, 16), at(-0.5f, 0, 0.035f));
  placed.append(kinelab::makeCylinder(32), at(0, 0, 0.035f, 0.055f, 0.055f, 0.2f));  // quill housing
  return placed;
}

// Frame 3 rides up and down with d3 (it is d3 above frame 2): the quill, passing through the housing.
TriangleMesh quill() {
  TriangleMesh mesh;
  mesh.append(kinelab::makeCylinder(24), at(0, 0, -0.8f, 0.022f, 0.022f, 0.8f));
  return mesh;
}

// Frame 4 turns with q4 at the quill's top; the tool's z axis points down (tool = Rx(180 deg)).
TriangleMesh gripper() {
  TriangleMesh mesh;
  mesh.append(kinelab::makeCylinder(32), at(0, 0, 0, 0.05f, 0.05f, 0.02f));  // flange
  const TriangleMesh box = kinelab::makeBox();
  mesh.append(box, at(0, 0, 0.02f, 0.11f, 0.03f, 0.015f));         // finger carrier, along x4
  mesh.append(box, at(0.045f, 0, -0.07f, 0.012f, 0.025f, 0.09f));  // fingers, down along the tool z
  mesh.append(box, at(-0.045f, 0, -0.07f, 0.012f, 0.025f, 0.09f));
  return mesh;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_FOLDER\n", argv[0]);
    return 2;
  }
  const std::string folder = argv[1];
  const char* const note = "Kinelab seed SCARA mesh, made by render/tools/make_seed_scara_meshes.cpp";
  try {
    kinelab::writeObj(base(), folder + "/base.obj", note);
    kinelab::writeObj(link1(), folder + "/link1.obj", note);
    kinelab::writeObj(link2(), folder + "/link2.obj", note);
    kinelab::writeObj(quill(), folder + "/quill.obj", note);
    kinelab::writeStl(gripper(), folder + "/gripper.stl", note);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
