// STL (binary and ASCII) and Wavefront OBJ read without assimp: the browser build's mesh reader
// (assimp with its importers is heavy for a page), checked against assimp in the native tests.
#pragma once

#include <string>

#include "triangle_mesh.hpp"

namespace kinelab {

/// The triangles of an STL or OBJ file, chosen by the file's extension (either case). STL: every
/// facet's own normal (computed from its corners where the file's is zero). OBJ: `v`, `vn` and
/// `f` (v, v/t, v//n, v/t/n, negative indices counting back), polygons split into fans; a face
/// without normals gets each corner's average of the unit normals of the faces that share its
/// position. Other OBJ statements (vt, g, o, s, usemtl, mtllib) are skipped. Throws
/// std::runtime_error naming the file (and the line for OBJ) when it cannot be read, is of another
/// format, or holds no triangles.
TriangleMesh readPlainMeshFile(const std::string& path);

/// True for the extensions readPlainMeshFile reads (.stl, .obj, either case).
bool isPlainMeshFile(const std::string& path);

}  // namespace kinelab
