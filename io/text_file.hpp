// Reading a user's text file whole, with its size checked before it is read.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace kinelab {

/// Robot and scene files larger than this are refused before they are read.
inline constexpr std::size_t kMaxInputFileBytes = 16u << 20;

/// The whole content of a file of at most kMaxInputFileBytes; a folder, an unreadable file or a
/// larger one becomes a FileError (before a byte of a large file is read).
std::string readTextFile(const std::string& path);

/// While one lives, every file readTextFile reads on this thread is listed (as an absolute path,
/// once, in the order first read): what a lesson exported as one file must carry with it.
class RecordedReads {
 public:
  RecordedReads();
  ~RecordedReads();
  RecordedReads(const RecordedReads&) = delete;
  RecordedReads& operator=(const RecordedReads&) = delete;
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  friend std::string readTextFile(const std::string& path);
  std::vector<std::string> paths_;
  RecordedReads* outer_;  ///< the one this one hides (each sees only the reads of its own time)
};

/// `file` as a written file in `folder` should name it: relative to the folder (so the two move
/// together), or as it is when it has no relative form (another drive, an empty path).
std::string pathRelativeTo(const std::string& folder, const std::string& file);

}  // namespace kinelab
