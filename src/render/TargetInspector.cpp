// Views and dumps of the named render targets (render/TargetInspector.h).

#include "render/TargetInspector.h"

#include "core/Error.h"
#include "core/Image.h"
#include "core/Paths.h"
#include "gl/Debug.h"
#include "gl/ShaderLibrary.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace pfx {
namespace {

int layerCount(const gl::Texture& t) {
    if (t.target() == GL_TEXTURE_CUBE_MAP) {
        return 6;
    }
    return t.target() == GL_TEXTURE_2D_ARRAY ? t.layers() : 1;
}

/// A float 2D texture's raw values (1 or 3 channels), top row first.
ImageF readFloats(const gl::Texture& src, gl::Texture::ReadPath path) {
    const std::vector<std::byte> raw = src.read(0, 0, GL_FLOAT, path);
    const auto* values = reinterpret_cast<const float*>(raw.data());
    const int c = src.info().components;
    ImageF f(src.size().x, src.size().y, c == 1 ? 1 : 3);
    for (std::size_t p = 0; p < std::size_t(f.width) * f.height; ++p) {
        for (int k = 0; k < f.channels; ++k) {
            f.pixels[p * f.channels + k] = k < c ? values[p * c + k] : 0.0f;
        }
    }
    flipRows(f); // GL rows are bottom first; ImageF is top first
    return f;
}

} // namespace

gl::ProgramDesc TargetInspector::programDesc() {
    return ViewProgram{}.desc;
}

void TargetInspector::start(gl::ShaderLibrary& shaders, const gl::GlInfo& info) {
    m_program = &shaders.get(m_handles.desc);
    m_readPath = info.hasTextureReadback ? gl::Texture::ReadPath::GetTexImage
                                         : gl::Texture::ReadPath::Framebuffer;
}

TargetInspector::TargetInspector()
    : m_fbo(gl::Framebuffer::create("target view")),
      m_valueSampler(gl::Sampler::create(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE)),
      m_emptyVao(gl::VertexArray::create()) {
    m_valueSampler.setDepthCompare(false);
}

const TargetDesc* TargetInspector::find(const std::string& name) const {
    const auto it = std::find_if(m_targets.begin(), m_targets.end(),
                                 [&](const TargetDesc& t) { return t.name == name; });
    return it == m_targets.end() ? nullptr : &*it;
}

void TargetInspector::viewInto(const TargetDesc& desc, int layer, gl::Texture2D& dst) {
    const gl::Texture* src = desc.texture();
    if (src == nullptr || src->id() == 0) {
        return;
    }
    const gl::Program& p = *m_program;
    const ViewProgram& h = m_handles;
    m_fbo.attachColor(0, dst);
    m_fbo.setDrawBuffers(1);
    m_fbo.bindWithViewport(dst.size());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    p.use();
    int kind = 0;
    gl::TextureUnit unit = h.source2D;
    if (src->target() == GL_TEXTURE_2D_ARRAY) {
        kind = 1;
        unit = h.sourceArray;
    } else if (src->target() == GL_TEXTURE_CUBE_MAP) {
        kind = 2;
        unit = h.sourceCube;
    }
    src->bind(unit);
    const bool depth = src->info().depth;
    if (depth) {
        m_valueSampler.bind(unit); // values, not comparisons, for a shadow map
    }
    p.set(h.kind, kind);
    p.set(h.layer, std::clamp(layer, 0, layerCount(*src) - 1));
    p.set(h.channels, static_cast<int>(desc.channels));
    p.set(h.range, desc.range);
    p.set(h.srgb, desc.linearColor ? 1 : 0);
    m_emptyVao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (depth) {
        gl::Sampler::unbind(unit);
    }
    gl::Framebuffer::bindDefault();
}

Image TargetInspector::view(const TargetDesc& desc, int layer) {
    const gl::Texture* src = desc.texture();
    if (src == nullptr || src->id() == 0) {
        throw RuntimeError("target '" + desc.name + "' has no texture yet (render a frame first)");
    }
    gl::Texture2D dst(src->size(), GL_RGBA8);
    viewInto(desc, layer, dst);
    m_fbo.attachColor(0, dst);
    Image img(dst.size().x, dst.size().y, 4);
    m_fbo.readPixels(dst.size(), img.pixels.data());
    m_fbo.detachColor(0); // dst dies here
    gl::Framebuffer::bindDefault();
    flipRows(img);
    return img;
}

std::vector<std::filesystem::path> TargetInspector::dump(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir)) {
        throw UsageError("--dump-targets: cannot create directory '" + utf8(dir) + "'");
    }
    std::vector<std::filesystem::path> written;
    nlohmann::json index = nlohmann::json::array();
    for (const TargetDesc& desc : m_targets) {
        const gl::Texture* src = desc.texture();
        if (src == nullptr || src->id() == 0) {
            continue;
        }
        const int layers = layerCount(*src);
        const gl::FormatInfo& fmt = src->info();
        for (int layer = 0; layer < layers; ++layer) {
            std::string stem = desc.name;
            if (layers > 1) {
                stem += '-';
                stem += std::to_string(layer);
            }
            const auto png = dir / (stem + ".png");
            savePng(png, view(desc, layer));
            written.push_back(png);
            nlohmann::json entry = {{"name", desc.name},
                                    {"layer", layer},
                                    {"png", utf8(png.filename())},
                                    {"format", std::string(fmt.name)},
                                    {"size", {src->size().x, src->size().y}},
                                    {"png_range", {desc.range.x, desc.range.y}},
                                    {"note", desc.note}};
            // Depth read through a framebuffer (no glGetTexImage): its PNG view only.
            const bool readable = !fmt.depth || m_readPath == gl::Texture::ReadPath::GetTexImage;
            if (fmt.floating && layer == 0 && src->target() == GL_TEXTURE_2D && !readable) {
                entry["raw"] = nullptr;
                entry["raw_note"] = "depth values cannot be read back on this GL";
            } else if (fmt.floating && layer == 0 && src->target() == GL_TEXTURE_2D) {
                const auto pfm = dir / (stem + ".pfm");
                savePfm(pfm, readFloats(*src, m_readPath));
                written.push_back(pfm);
                entry["raw"] = utf8(pfm.filename());
            }
            index.push_back(entry);
        }
    }
    const auto indexPath = dir / "index.json";
    writeFile(indexPath, index.dump(2) + "\n", "target index");
    written.push_back(indexPath);
    return written;
}

} // namespace pfx
