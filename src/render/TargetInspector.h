#pragma once
/// The named render targets as people look at them: the buffers panel's view
/// of any target (a channel, a value range, a layer or cube face, as 8-bit
/// colour) and --dump-targets (PNG views, raw float files, index.json).

#include "core/Image.h"
#include "gl/Framebuffer.h"
#include "gl/Program.h"
#include "gl/Texture.h"
#include "gl/VertexArray.h"
#include "render/Pass.h"

#include <filesystem>
#include <string>
#include <vector>

namespace pfx {

namespace gl {
class ShaderLibrary;
struct GlInfo;
} // namespace gl

class TargetInspector {
public:
    TargetInspector();
    /// Asks `shaders` for its program (inside the renderer's start batch); `info` says how
    /// textures are read back.
    void start(gl::ShaderLibrary& shaders, const gl::GlInfo& info);

    void add(TargetDesc target) { m_targets.push_back(std::move(target)); }
    const std::vector<TargetDesc>& targets() const { return m_targets; }
    const TargetDesc* find(const std::string& name) const;

    /// Renders target `desc` (layer / cube face `layer`) as 8-bit colour into an image.
    Image view(const TargetDesc& desc, int layer);
    /// Renders it into `dst` (the buffers panel); dst's size is kept.
    void viewInto(const TargetDesc& desc, int layer, gl::Texture2D& dst);
    /// Writes every target that has a texture: PNG views, raw float files for 2D float
    /// targets, index.json; returns the files written.
    std::vector<std::filesystem::path> dump(const std::filesystem::path& dir);

    static gl::ProgramDesc programDesc();

private:
    struct ViewProgram {
        gl::ProgramDesc desc{"target-view", "common/fullscreen.vert", "post/targetview.frag"};
        gl::TextureUnit source2D{desc, "uSource2D"};
        gl::TextureUnit sourceArray{desc, "uSourceArray"};
        gl::TextureUnit sourceCube{desc, "uSourceCube"};
        gl::Uniform<int> kind{desc, "uKind"};
        gl::Uniform<int> layer{desc, "uLayer"};
        gl::Uniform<int> channels{desc, "uChannels"};
        gl::Uniform<glm::vec2> range{desc, "uRange"};
        gl::Uniform<int> srgb{desc, "uSrgb"};
    };

    std::vector<TargetDesc> m_targets;
    ViewProgram m_handles;
    const gl::Program* m_program = nullptr;
    gl::Texture::ReadPath m_readPath = gl::Texture::ReadPath::GetTexImage;
    gl::Framebuffer m_fbo;
    gl::Sampler m_valueSampler; ///< reads depth targets as values, whatever their compare mode
    gl::VertexArray m_emptyVao;
};

} // namespace pfx
