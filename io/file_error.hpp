// An error in a user file, naming the file, the line and the key
// (e.g. "scara.yaml:14: joints[2].limits: lower 1.2 > upper 0.5").
#pragma once

#include <stdexcept>
#include <string>

namespace kinelab {

/// what() is the full one-line message: "file:line: key: message" (line and key left out when unknown).
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& file, int line, const std::string& key, const std::string& message);
};

/// `text` with control characters escaped (\n, \t, \x1b), so that a message stays one line
/// whatever the user typed.
std::string escapedControls(const std::string& text);

/// User text for a message, in quotes: whole when short, else its start and its length, so that a
/// 30,000-character entry does not become a 30,000-character message.
std::string quote(const std::string& text);

}  // namespace kinelab
