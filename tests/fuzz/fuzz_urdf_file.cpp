// libFuzzer target: the URDF reader. Any input is a FileError naming the file, or a robot.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "urdf_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = "fuzz.urdf";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    kinelab::parseUrdf(text, file);
  } catch (const kinelab::FileError& e) {
    kinelab::fuzz::checkFileMessage(e.what(), text, file);
  }
  return 0;
}
