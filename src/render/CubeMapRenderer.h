#pragma once
/// Renders the lit scene onto the six faces of a cube map from one point:
/// the glass object's environment (task 2) and the per-pixel fisheye's
/// panorama share it.
///
/// Face cameras follow OpenGL's cube-map convention (the face table of the
/// GL specification, 8.13): face +X looks along +X with up -Y, -X along -X
/// with up -Y, +Y along +Y with up +Z, -Y along -Y with up -Z, +Z along +Z
/// with up -Y, -Z along -Z with up -Y, each with a 90 degree square frustum.
/// The "up = -Y" faces turn the framebuffer's bottom-up rows into the
/// top-down rows a cube face stores, so the six images join seamlessly.

#include "gl/Framebuffer.h"
#include "gl/Texture.h"
#include "render/FrameContext.h"

#include <array>
#include <cstdint>

namespace pfx {

class CubeMapRenderer {
public:
    /// View matrix of face `face` (0..5 = +X, -X, +Y, -Y, +Z, -Z) seen from `center`.
    static glm::mat4 faceView(int face, glm::vec3 center);
    /// The scene view of one face (of kind CubeFace or EyeCubeFace).
    static SceneView faceSceneView(int face, glm::vec3 center, int size, float nearPlane,
                                   float farPlane, std::uint32_t exclude,
                                   ViewKind kind = ViewKind::CubeFace);

    /// Allocates faces of `size` x `size` (RGBA16F, linear colour) when the size or
    /// the mipmap choice changed (then true: the faces hold nothing yet); cheap otherwise.
    bool ensure(int size, bool mipmaps, const char* name);

    /// Draws the lit scene seen from `center` onto every face, then the mip chain, as
    /// views of `kind` (EyeCubeFace: `center` is the camera's eye).
    void render(FrameContext& ctx, glm::vec3 center, float nearPlane, float farPlane,
                std::uint32_t exclude, ViewKind kind);

    const gl::TextureCube& texture() const { return m_color; }
    int size() const { return m_size; }

private:
    gl::TextureCube m_color;
    gl::Renderbuffer m_depth;
    std::array<gl::Framebuffer, 6> m_fbos;
    int m_size = 0;
    bool m_mipmaps = false;
};

} // namespace pfx
