// libFuzzer target: the page's STL and OBJ reader. The first byte picks the extension; the rest is
// the file. Any input is an error naming the file, or a mesh whose every index names a vertex.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fuzz_support.hpp"
#include "plain_mesh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string file = "/tmp/kinelab-fuzz-mesh-" + std::to_string(getpid()) + (data[0] & 1 ? ".stl" : ".obj");
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  try {
    const kinelab::TriangleMesh mesh = kinelab::readPlainMeshFile(file);
    if (mesh.normals.size() != mesh.positions.size())
      kinelab::fuzz::finding("normals and positions differ in number", file);
    for (const std::uint32_t index : mesh.indices)
      if (index >= mesh.positions.size()) kinelab::fuzz::finding("an index past the vertices", std::to_string(index));
  } catch (const std::runtime_error& e) {
    kinelab::fuzz::checkFileMessage(e.what(), std::string(reinterpret_cast<const char*>(data), size),
                                    "mesh file " + file);
  }
  return 0;
}
