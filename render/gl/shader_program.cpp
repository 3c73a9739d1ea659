// Compiling and linking GLSL programs from files, with the log in the error.
#include "shader_program.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kinelab {
namespace {

GLenum stageOf(const std::string& file) {
  const std::string extension = std::filesystem::path(file).extension().string();
  if (extension == ".vert") return GL_VERTEX_SHADER;
  if (extension == ".frag") return GL_FRAGMENT_SHADER;
  throw ShaderError(file + ": unknown shader stage (expected .vert or .frag)");
}

std::string infoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  if (is_program)
    glGetProgramInfoLog(object, length, nullptr, log.data());
  else
    glGetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

}  // namespace

std::string shaderDirectory() {
  if (const char* env = std::getenv("KINELAB_SHADERS"); env && *env) return env;
  return KINELAB_SHADER_DIR;
}

ShaderProgram::ShaderProgram(const std::string& directory, const std::vector<std::string>& files, GlFlavour flavour) {
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  program_ = glCreateProgram();
  for (const std::string& name : files) {
    const std::string path = (std::filesystem::path(directory) / name).string();
    std::ifstream in(path);
    if (!in) {
      cleanup();
      glDeleteProgram(program_);
      throw ShaderError("shader file " + path + ": cannot open it (set KINELAB_SHADERS to the shaders/ folder)");
    }
    std::stringstream text;
    text << glslPreamble(flavour) << in.rdbuf();
    const std::string source = text.str();
    const GLuint shader = glCreateShader(stageOf(name));
    shaders.push_back(shader);
    const char* source_ptr = source.c_str();
    glShaderSource(shader, 1, &source_ptr, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      const std::string log = infoLog(shader, false);
      cleanup();
      glDeleteProgram(program_);
      throw ShaderError("shader file " + path + ": compile failed (" + glFlavourName(flavour) + "):\n" + log);
    }
    glAttachShader(program_, shader);
  }
  glLinkProgram(program_);
  cleanup();
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(program_, true);
    glDeleteProgram(program_);
    std::string names;
    for (const std::string& f : files) names += (names.empty() ? "" : ", ") + f;
    throw ShaderError("shader program (" + names + ") in " + directory + ": link failed:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

}  // namespace kinelab
