// Reading a user's text file whole, with its size checked before it is read.
#pragma once

#include <cstddef>
#include <string>

namespace kinelab {

/// Robot and scene files larger than this are refused before they are read.
inline constexpr std::size_t kMaxInputFileBytes = 16u << 20;

/// The whole content of a file of at most kMaxInputFileBytes; a folder, an unreadable file or a
/// larger one becomes a FileError (before a byte of a large file is read).
std::string readTextFile(const std::string& path);

}  // namespace kinelab
