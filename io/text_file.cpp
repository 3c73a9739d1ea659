// Reading a user's text file whole.
#include "text_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "file_error.hpp"

namespace kinelab {

namespace {
thread_local RecordedReads* recording = nullptr;
}  // namespace

RecordedReads::RecordedReads() : outer_(recording) { recording = this; }
RecordedReads::~RecordedReads() { recording = outer_; }

std::string readTextFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw FileError(path, 0, "", "is a folder, not a file");
  const std::string too_large =
      "larger than " + std::to_string(kMaxInputFileBytes >> 20) + " MB: too large for a robot or scene file";
  const std::uintmax_t size =
      std::filesystem::is_regular_file(path, error) ? std::filesystem::file_size(path, error) : 0;
  if (!error && size > kMaxInputFileBytes) throw FileError(path, 0, "", too_large);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, 0, "", std::string("cannot open the file for reading (") + std::strerror(errno) + ")");
  // Read in pieces up to one byte past the limit: a pipe or a device has no size to ask for, and
  // a file may grow after it was asked.
  std::string content;
  char piece[1 << 16];
  while (content.size() <= kMaxInputFileBytes && in.read(piece, sizeof piece).gcount() > 0)
    content.append(piece, static_cast<std::size_t>(in.gcount()));
  if (content.size() > kMaxInputFileBytes) throw FileError(path, 0, "", too_large);
  if (in.bad()) throw FileError(path, 0, "", "reading the file failed");
  if (recording) {  // only what was read: a name tried as a file first is not a file the reader used
    const std::string absolute = std::filesystem::absolute(path, error).lexically_normal().string();
    if (std::find(recording->paths_.begin(), recording->paths_.end(), absolute) == recording->paths_.end())
      recording->paths_.push_back(absolute);
  }
  return content;
}

std::string pathRelativeTo(const std::string& folder, const std::string& file) {
  const std::string relative =
      std::filesystem::path(file).lexically_relative(std::filesystem::absolute(folder)).string();
  return relative.empty() ? file : relative;
}

}  // namespace kinelab
