// A GLSL program built from files in the shader folder, with errors that name the file and carry
// the compiler's or linker's log.
#pragma once

#include <Eigen/Dense>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl_api.hpp"
#include "gl_flavour.hpp"

namespace kinelab {

class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The shader folder: $KINELAB_SHADERS when set, else the source tree's shaders/ this build knows.
std::string shaderDirectory();

class ShaderProgram {
 public:
  /// Compiles and links the stages in `files` (names in `directory`, the stage from the extension:
  /// .vert, .frag), each after the preamble of `flavour`. Throws ShaderError "shaders/x.frag:
  /// cannot open" or "...: compile failed: LOG". Needs a current GL context of that flavour.
  ShaderProgram(const std::string& directory, const std::vector<std::string>& files,
                GlFlavour flavour = kPlatformGlFlavour);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }
  void set(const char* name, const Eigen::Matrix4f& m) const {
    glUniformMatrix4fv(uniform(name), 1, GL_FALSE, m.data());
  }
  void set(const char* name, const Eigen::Matrix3f& m) const {
    glUniformMatrix3fv(uniform(name), 1, GL_FALSE, m.data());
  }
  void set(const char* name, const Eigen::Vector4f& v) const { glUniform4fv(uniform(name), 1, v.data()); }
  void set(const char* name, const Eigen::Vector3f& v) const { glUniform3fv(uniform(name), 1, v.data()); }
  void set(const char* name, const Eigen::Vector2f& v) const { glUniform2fv(uniform(name), 1, v.data()); }
  void set(const char* name, float x) const { glUniform1f(uniform(name), x); }

 private:
  GLuint program_ = 0;
};

}  // namespace kinelab
