// Decoding an MP4 back into RGBA frames for the video tests (libavformat, libavcodec, libswscale).
#pragma once

#include <string>
#include <vector>

#include "image.hpp"

namespace kinelab::test {

struct DecodedVideo {
  int width = 0, height = 0;
  double fps = 0.0;
  std::string codec;
  std::vector<Image> frames;  ///< every frame, in presentation order
};

/// Throws std::runtime_error naming the file when it cannot be opened or decoded.
DecodedVideo decodeVideo(const std::string& path);

}  // namespace kinelab::test
