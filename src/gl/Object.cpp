#include "gl/Object.h"

namespace pfx::gl::detail {

void deleteObject(ObjectType type, GLuint id) {
    switch (type) {
    case ObjectType::Buffer:
        glDeleteBuffers(1, &id);
        break;
    case ObjectType::VertexArray:
        glDeleteVertexArrays(1, &id);
        break;
    case ObjectType::Texture:
        glDeleteTextures(1, &id);
        break;
    case ObjectType::Sampler:
        glDeleteSamplers(1, &id);
        break;
    case ObjectType::Framebuffer:
        glDeleteFramebuffers(1, &id);
        break;
    case ObjectType::Renderbuffer:
        glDeleteRenderbuffers(1, &id);
        break;
    case ObjectType::Shader:
        glDeleteShader(id);
        break;
    case ObjectType::Program:
        glDeleteProgram(id);
        break;
    case ObjectType::Query:
        glDeleteQueries(1, &id);
        break;
    case ObjectType::Count:
        break;
    }
}

} // namespace pfx::gl::detail
