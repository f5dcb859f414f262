#pragma once
// RAII wrappers for the few GL objects the renderer owns.
#include <GL/gl.h>
#include <GL/glcorearb.h>

#include <string>

namespace sfgm::render {

class ShaderProgram {
 public:
  ShaderProgram(const char* vertex_source, const char* fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  GLuint id() const { return program_; }
  GLint uniform(const char* name) const;

 private:
  GLuint program_ = 0;
};

// Throws std::runtime_error with the GL info log when compiling or linking fails.
GLuint compile_shader(GLenum type, const char* source);

}  // namespace sfgm::render
