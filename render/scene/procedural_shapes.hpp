// Procedural bodies: the unit shapes the scene scales into joints, links and obstacles, and the
// rounded bar that the shipped SCARA meshes are made of.
#pragma once

#include <memory>

#include "triangle_mesh.hpp"

namespace kinelab {

/// Radius 1, from z = 0 to z = 1, with caps; `segments` around the axis (>= 3).
TriangleMesh makeCylinder(int segments);
/// x, y in [-0.5, 0.5], z in [0, 1]: scaling z stretches it along its axis from the base.
TriangleMesh makeBox();
/// Radius 1 about the origin; `rings` from pole to pole (>= 2), `segments` around z (>= 3).
TriangleMesh makeSphere(int rings, int segments);
/// A flat bar with round ends (a SCARA link seen from above): the ends' centres at x = 0 and
/// x = length, half-width `radius` in y, z from 0 to `height`.
TriangleMesh makeRoundedBar(float length, float radius, float height, int segments_per_end);

/// Shared unit shapes at the renderer's resolution, built once.
const std::shared_ptr<const TriangleMesh>& unitCylinder();
const std::shared_ptr<const TriangleMesh>& unitBox();
const std::shared_ptr<const TriangleMesh>& unitSphere();
/// A coarse unit sphere for markers a few pixels wide (a tenth of the triangles: software
/// rasterisers pay per vertex).
const std::shared_ptr<const TriangleMesh>& markerSphere();

}  // namespace kinelab
