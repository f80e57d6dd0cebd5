// The lit scene's registrations and its per-view choices (render/LitScene.h).

#include "render/LitScene.h"

#include "core/Error.h"
#include "gl/ShaderLibrary.h"
#include "gl/State.h"
#include "render/Effect.h"
#include "render/FrameContext.h"
#include "render/GpuMesh.h"

#include <algorithm>

namespace pfx {
namespace {

constexpr const char* kSurfacesSampler = "uSurfaces";

} // namespace

std::vector<std::string> LitScene::samplersOf(const std::vector<EffectInfo>& techniques) {
    std::vector<std::string> table = {kSurfacesSampler};
    std::vector<std::string> owners = {"the renderer"};
    for (const EffectInfo& info : techniques) {
        for (const ShadingOption& option : info.shading) {
            for (const std::string& sampler : option.samplers) {
                const auto it = std::find(table.begin(), table.end(), sampler);
                if (it != table.end()) {
                    throw RuntimeError("internal error: the lit scene's sampler '" + sampler +
                                       "' is claimed by both " +
                                       owners[static_cast<std::size_t>(it - table.begin())] +
                                       " and " + info.name);
                }
                table.push_back(sampler);
                owners.push_back(info.name);
            }
        }
    }
    return table;
}

void SceneShading::define(std::string_view literal) {
    if (m_count == kMaxDefines) {
        throw RuntimeError("internal error: more than 8 scene shading defines");
    }
    m_defines[m_count++] = literal;
}

std::size_t SceneShading::key() const {
    std::uint64_t k = 0x9e3779b97f4a7c15ull;
    for (std::size_t i = 0; i < m_count; ++i) {
        k ^= std::hash<std::string_view>{}(m_defines[i]) + 0x9e3779b97f4a7c15ull + (k << 6) +
             (k >> 2);
    }
    return static_cast<std::size_t>(k);
}

const std::vector<std::string>& LitScene::samplers() {
    static const std::vector<std::string> table = samplersOf(effectRegistry());
    return table;
}

gl::ProgramDesc LitScene::programDesc(std::string name, std::string vertex, std::string fragment) {
    gl::ProgramDesc d{std::move(name), std::move(vertex), std::move(fragment)};
    d.samplers = samplers();
    return d;
}

gl::ProgramDesc LitScene::objectProgramDesc(std::string name, std::string vertex,
                                            std::string fragment, bool gbuffer) {
    gl::ProgramDesc d = programDesc(std::move(name), std::move(vertex), std::move(fragment));
    if (gbuffer) {
        d.defines.push_back("GBUFFER");
    } else {
        d.shaded = true;
    }
    return d;
}

gl::TextureUnit LitScene::surfacesUnit() {
    return gl::TextureUnit(0);
}

std::size_t LitScene::KeyHash::operator()(const Key& k) const {
    const std::uint64_t mixed = k.shading ^
                                (static_cast<std::uint64_t>(k.program) * 0x100000001b3ull) ^
                                (static_cast<std::uint64_t>(k.variant) << 48);
    return static_cast<std::size_t>(mixed ^ (mixed >> 32));
}

LitScene::LitScene(gl::ShaderLibrary& shaders, ShadedProgram park, ShadedProgram sky)
    : m_shaders(shaders) {
    addProgram(std::move(park));
    addProgram(std::move(sky));
}

int LitScene::addProgram(ShadedProgram program) {
    if (!program) {
        return -1;
    }
    m_programs.push_back(std::move(program));
    return static_cast<int>(m_programs.size() - 1);
}

void LitScene::addShading(int owner, const ShadingOption& option, ShadingPart part) {
    if (part.textures.size() != option.samplers.size() ||
        part.blocks.size() != option.blocks.size()) {
        throw RuntimeError("internal error: shading part '" + option.define + "' binds " +
                           std::to_string(part.textures.size()) + " textures and " +
                           std::to_string(part.blocks.size()) + " blocks; its option declares " +
                           std::to_string(option.samplers.size()) + " and " +
                           std::to_string(option.blocks.size()));
    }
    if (m_parts.size() == kMaxParts) {
        throw RuntimeError("internal error: more than 16 shading parts");
    }
    Part p{owner, std::move(part), {}, {}};
    const std::vector<std::string>& table = samplers();
    for (const std::string& sampler : option.samplers) {
        const auto it = std::find(table.begin(), table.end(), sampler);
        if (it == table.end()) {
            throw RuntimeError("internal error: shading part '" + option.define + "': sampler '" +
                               sampler + "' is not in the registry's options");
        }
        p.units.emplace_back(static_cast<GLuint>(it - table.begin()));
    }
    for (const std::string& block : option.blocks) {
        p.blockBindings.push_back(m_shaders.blocks().at(block));
    }
    m_parts.push_back(std::move(p));
}

void LitScene::addObject(int owner, SceneObject object) {
    if (m_objects.size() == kMaxObjects) {
        throw RuntimeError("internal error: more than 8 scene objects");
    }
    if (static_cast<bool>(object.program) != static_cast<bool>(object.draw) ||
        static_cast<bool>(object.gbufferProgram) != static_cast<bool>(object.drawGBuffer) ||
        (object.drawTransparent && !object.program)) {
        throw RuntimeError("internal error: a scene object has a program without its draw, "
                           "or a draw without its program");
    }
    m_objectOwners.push_back(owner);
    m_objectPrograms.push_back(addProgram(object.program));
    m_objectGBufferPrograms.push_back(addProgram(object.gbufferProgram));
    m_objects.push_back(std::move(object));
}

void LitScene::setParkShading(int owner, ParkShading shading) {
    if (m_parkShading) {
        throw RuntimeError("internal error: two techniques replace the park's shading");
    }
    m_parkShadingOwner = owner;
    m_parkShadingProgram = addProgram(shading.program);
    m_parkShadingSky = addProgram(shading.sky);
    m_parkShading = std::make_unique<ParkShading>(std::move(shading));
}

const gl::Program* LitScene::resolve(int program, const SceneShading& shading) {
    const ShadedProgram& choice = m_programs[static_cast<std::size_t>(program)];
    const Key key{program, choice.variant(), shading.key()};
    const auto it = m_built.find(key);
    if (it != m_built.end()) {
        return it->second;
    }
    gl::ProgramDesc desc = choice.desc(key.variant);
    if (desc.shaded) {
        for (std::size_t i = 0; i < shading.count(); ++i) {
            desc.defines.emplace_back(shading.at(i));
        }
    }
    const gl::Program* built = &m_shaders.get(desc);
    m_built.emplace(key, built);
    return built;
}

LitScene::Plan LitScene::plan(const SceneView& view, std::uint32_t enabled) {
    const auto on = [enabled](int owner) { return (enabled >> owner & 1u) != 0; };
    Plan p;
    for (std::size_t i = 0; i < m_parts.size(); ++i) {
        const Part& part = m_parts[i];
        if (on(part.owner) && part.part.applies(view)) {
            p.shading.define(part.part.define);
            p.parts |= 1u << i;
        }
    }
    const bool replaced = m_parkShading && on(m_parkShadingOwner);
    const std::uint32_t only = replaced && m_parkShading->only ? m_parkShading->only() : 0u;
    const bool whole = replaced && only == 0;
    p.parkShading = replaced ? m_parkShading.get() : nullptr;
    p.park = resolve(whole ? m_parkShadingProgram : 0, p.shading);
    p.sky = resolve(whole && m_parkShadingSky >= 0 ? m_parkShadingSky : 1, p.shading);
    if (replaced && !whole) {
        p.parkShaded = resolve(m_parkShadingProgram, p.shading);
        p.parkShadedTags = only;
    }
    p.exclude = view.exclude;
    for (std::size_t i = 0; i < m_objects.size(); ++i) {
        if (!on(m_objectOwners[i])) {
            continue;
        }
        p.exclude |= m_objects[i].tags;
        if (m_objectPrograms[i] >= 0 && (view.exclude & m_objects[i].tags) == 0) {
            p.objects[i] = resolve(m_objectPrograms[i], p.shading);
        }
    }
    return p;
}

LitScene::GBufferPlan LitScene::planGBuffer(std::uint32_t enabled) {
    GBufferPlan p;
    const SceneShading none;
    for (std::size_t i = 0; i < m_objects.size(); ++i) {
        if ((enabled >> m_objectOwners[i] & 1u) != 0 && m_objectGBufferPrograms[i] >= 0) {
            p.objects[i] = resolve(m_objectGBufferPrograms[i], none);
            p.exclude |= m_objects[i].tags;
        }
    }
    return p;
}

void LitScene::bindShading(const Plan& plan) const {
    for (std::size_t i = 0; i < m_parts.size(); ++i) {
        if ((plan.parts >> i & 1u) == 0) {
            continue;
        }
        const Part& part = m_parts[i];
        for (std::size_t t = 0; t < part.units.size(); ++t) {
            const SceneTexture& texture = part.part.textures[t];
            texture.texture().bind(part.units[t]);
            if (texture.sampler != nullptr) {
                texture.sampler->bind(part.units[t]);
            }
        }
        for (std::size_t b = 0; b < part.blockBindings.size(); ++b) {
            part.part.blocks[b]->bindBase(part.blockBindings[b]);
        }
    }
}

std::size_t LitScene::replacements(std::uint32_t enabled, std::span<MeshReplacement> out) const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < m_objects.size(); ++i) {
        const SceneObject& o = m_objects[i];
        if ((enabled >> m_objectOwners[i] & 1u) == 0 || !o.replacement) {
            continue;
        }
        MeshReplacement r;
        if (o.replacement(r)) {
            if (n == out.size()) {
                throw RuntimeError("internal error: more than " + std::to_string(out.size()) +
                                   " objects replace their meshes");
            }
            out[n++] = r;
        }
    }
    return n;
}

void LitScene::draw(FrameContext& ctx, const SceneView& view, const Plan& plan,
                    const GpuMesh& sky) {
    const bool whole = plan.parkShaded == nullptr;
    plan.park->use();
    if (whole && plan.parkShading != nullptr && plan.parkShading->use) {
        plan.parkShading->use(*plan.park);
    }
    bindShading(plan);
    DrawFilter filter;
    filter.exclude = plan.exclude | plan.parkShadedTags;
    filter.fineMeshes = view.lens();
    const ViewSelection selection = ctx.viewSelection(view);
    ctx.drawScene(filter.within(selection));
    if (!whole) {
        plan.parkShaded->use();
        if (plan.parkShading->use) {
            plan.parkShading->use(*plan.parkShaded);
        }
        DrawFilter shaded = filter;
        shaded.exclude = plan.exclude;
        shaded.only = plan.parkShadedTags;
        ctx.drawScene(shaded);
    }
    for (std::size_t i = 0; i < m_objects.size(); ++i) {
        if (plan.objects[i] != nullptr) {
            plan.objects[i]->use();
            m_objects[i].draw({ctx, view, *plan.objects[i]});
        }
    }
    gl::setWireframe(ctx.info, false);
    plan.sky->use();
    if (whole && plan.parkShading != nullptr && plan.parkShading->useSky) {
        plan.parkShading->useSky(*plan.sky);
    }
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE); // seen from inside
    sky.draw();
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    ++ctx.draws.calls;
    for (std::size_t i = 0; i < m_objects.size(); ++i) {
        if (plan.objects[i] != nullptr && m_objects[i].drawTransparent) {
            plan.objects[i]->use();
            m_objects[i].drawTransparent({ctx, view, *plan.objects[i]});
        }
    }
}

void LitScene::drawGBuffer(FrameContext& ctx, const GBufferPlan& plan, const gl::Program& program) {
    for (std::size_t i = 0; i < m_objects.size(); ++i) {
        if (plan.objects[i] != nullptr) {
            plan.objects[i]->use();
            m_objects[i].drawGBuffer({ctx, ctx.camera, *plan.objects[i]});
        }
    }
    program.use();
    DrawFilter filter;
    filter.exclude = plan.exclude;
    filter.fineMeshes = ctx.camera.lens();
    const ViewSelection selection = ctx.viewSelection(ctx.camera);
    ctx.drawScene(filter.within(selection));
}

} // namespace pfx
