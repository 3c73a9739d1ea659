// An H.264 video written frame by frame through Debian's libavcodec/libavformat (libx264 inside):
// the headless renderer's frames become an MP4 a lecturer can drop into slides. Written to a
// temporary file and renamed when finished, so a failed or interrupted run leaves no half video.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "image.hpp"

namespace kinelab {

class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VideoWriter {
 public:
  /// An MP4 at `path` of width x height frames (both even, as 4:2:0 chroma needs) at `fps`.
  /// Throws VideoError naming the file and what failed (no H.264 encoder, a folder that does not
  /// exist, odd sizes).
  VideoWriter(const std::string& path, int width, int height, int fps);
  ~VideoWriter();  ///< without finish(): the temporary file is removed
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes one RGBA frame of the writer's size (std::invalid_argument for another size).
  void write(const Image& frame);
  /// Flushes the encoder, writes the MP4's index and renames the file into place. Returns the
  /// number of frames written.
  long finish();
  /// The encoder's name, e.g. "libx264".
  std::string encoderName() const;

 private:
  struct Codec;
  std::unique_ptr<Codec> codec_;
  std::string path_, temporary_;
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace kinelab
