// What every fuzz target checks besides "no crash": an error is one of Kinelab's own, in its own
// words (no yaml-cpp or standard-library text), names what it is about, and nothing is reported
// through a raw std::bad_alloc. A violation aborts, which libFuzzer records as a finding.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace kinelab::fuzz {

[[noreturn]] inline void finding(const std::string& what, const std::string& message) {
  std::fprintf(stderr, "FINDING: %s: %s\n", what.c_str(), message.c_str());
  std::abort();
}

/// Library internals that must never reach a user's message (unless the user typed them: messages
/// quote what they are about).
inline void checkOwnWords(const std::string& message, const std::string& input) {
  if (message.empty()) finding("empty message", message);
  for (const char* internal : {"yaml-cpp", "YAML::", "std::", "basic_string", "_M_", "stod", "stoi", "bad conversion",
                               "bad file", "vector::", "map::at", "filesystem error"})
    if (message.find(internal) != std::string::npos && input.find(internal) == std::string::npos)
      finding(std::string("library words '") + internal + "'", message);
}

/// A file error must start with the file's name.
inline void checkFileMessage(const std::string& message, const std::string& input, const std::string& file) {
  checkOwnWords(message, input);
  if (message.rfind(file, 0) != 0) finding("the message does not name " + file, message);
}

}  // namespace kinelab::fuzz
