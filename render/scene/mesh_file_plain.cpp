// loadMeshFile in the browser: STL and OBJ through the plain reader (no assimp in the page).
#include "link_meshes.hpp"
#include "plain_mesh_reader.hpp"

namespace kinelab {

TriangleMesh loadMeshFile(const std::string& path) { return readPlainMeshFile(path); }

}  // namespace kinelab
