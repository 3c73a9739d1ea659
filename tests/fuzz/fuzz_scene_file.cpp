// libFuzzer target: the scene-file reader (its robot, path, IK start, CLIK settings, display).
// Any input is a FileError naming the scene file (or its robot file), or a scene.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = kinelab::assetDirectory() + "/scenes/fuzz.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A scene may name any file as its robot; the fuzzer keeps to the presets and the test data
  // (reading /dev/stdin would wait for input, which is not a bug).
  if (text.find("/dev") != std::string::npos || text.find("/proc") != std::string::npos) return 0;
  try {
    kinelab::parseSceneFile(text, file);
  } catch (const kinelab::FileError& e) {
    kinelab::fuzz::checkOwnWords(e.what(), text);
  }
  return 0;
}
