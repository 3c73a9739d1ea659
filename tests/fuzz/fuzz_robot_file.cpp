// libFuzzer target: the robot-file reader. Any input is a FileError naming the file, or a robot.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Named as a file among the presets, so that mesh paths in visuals resolve as the presets' do.
  static const std::string file = kinelab::assetDirectory() + "/robots/fuzz.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    kinelab::parseRobotFile(text, file);
  } catch (const kinelab::FileError& e) {
    kinelab::fuzz::checkFileMessage(e.what(), text, file);
  }
  return 0;
}
