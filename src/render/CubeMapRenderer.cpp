#include "render/CubeMapRenderer.h"

#include <glm/gtc/matrix_transform.hpp>

namespace pfx {
namespace {

struct FaceAxes {
    glm::vec3 forward;
    glm::vec3 up;
};

// OpenGL's cube-map face table (GL 4.6 spec, table 8.19), as cameras.
constexpr std::array<FaceAxes, 6> kFaces = {{
    {{1, 0, 0}, {0, -1, 0}},
    {{-1, 0, 0}, {0, -1, 0}},
    {{0, 1, 0}, {0, 0, 1}},
    {{0, -1, 0}, {0, 0, -1}},
    {{0, 0, 1}, {0, -1, 0}},
    {{0, 0, -1}, {0, -1, 0}},
}};

} // namespace

glm::mat4 CubeMapRenderer::faceView(int face, glm::vec3 center) {
    const FaceAxes& f = kFaces[static_cast<std::size_t>(face)];
    return glm::lookAt(center, center + f.forward, f.up);
}

SceneView CubeMapRenderer::faceSceneView(int face, glm::vec3 center, int size, float nearPlane,
                                         float farPlane, std::uint32_t exclude, ViewKind kind) {
    SceneView v;
    v.kind = kind;
    v.view = faceView(face, center);
    v.proj = glm::perspective(glm::radians(90.0f), 1.0f, nearPlane, farPlane);
    v.eye = center;
    v.size = {size, size};
    v.projection = {nearPlane, farPlane, 0.0f, 0.0f};
    v.exclude = exclude;
    return v;
}

bool CubeMapRenderer::ensure(int size, bool mipmaps, const char* name) {
    if (size == m_size && mipmaps == m_mipmaps && m_color.id() != 0) {
        return false;
    }
    m_size = size;
    m_mipmaps = mipmaps;
    m_color = gl::TextureCube(size, GL_RGBA16F, mipmaps ? gl::kFullMipChain : 1);
    m_color.setFilter(mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
    m_depth = gl::Renderbuffer({size, size}, GL_DEPTH_COMPONENT24);
    for (int face = 0; face < 6; ++face) {
        gl::Framebuffer& fb = m_fbos[static_cast<std::size_t>(face)];
        fb = gl::Framebuffer::create(std::string(name) + " face " + std::to_string(face));
        fb.attachCubeFace(0, m_color, face);
        fb.attachDepth(m_depth);
        fb.setDrawBuffers(1);
        fb.check();
    }
    return true;
}

void CubeMapRenderer::render(FrameContext& ctx, glm::vec3 center, float nearPlane, float farPlane,
                             std::uint32_t exclude, ViewKind kind) {
    for (int face = 0; face < 6; ++face) {
        m_fbos[static_cast<std::size_t>(face)].bindWithViewport({m_size, m_size});
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        ctx.drawLitScene(faceSceneView(face, center, m_size, nearPlane, farPlane, exclude, kind));
    }
    if (m_mipmaps) {
        m_color.generateMipmaps();
    }
    gl::Framebuffer::bindDefault();
    glViewport(0, 0, ctx.targets.size.x, ctx.targets.size.y);
}

} // namespace pfx
