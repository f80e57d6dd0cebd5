// parkfx render | gallery | list: headless rendering through the same
// Renderer as the viewer, on an EGL context.

#include "cli/Commands.h"

#include "core/Error.h"
#include "core/Image.h"
#include "gl/Context.h"
#include "render/Embedded.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "render/Settings.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace pfx::cli {
namespace {

constexpr Size2 kDefaultSize{800, 600};

CameraPose cameraFor(const Options& o, const Preset& preset) {
    return o.camera ? *o.camera : presetCamera(preset);
}

/// Renders `frames` frames at a fixed time step.
void renderFrames(Renderer& r, const Options& o, const Preset& preset, Size2 size, int frames) {
    FrameInput in;
    in.size = {size.width, size.height};
    in.camera = cameraFor(o, preset);
    in.dt = o.timeStep;
    for (int i = 0; i < frames; ++i) {
        in.time = static_cast<double>(i) * o.timeStep;
        r.render(in);
    }
}

} // namespace

void printDriverNotes(const gl::Context& ctx) {
    for (const std::string& note : gl::driverNotes(ctx.info())) {
        std::cerr << "parkfx: note: " << note << "\n";
    }
}

void requireDrawingDriver(const gl::Context& ctx) {
    if (ctx.info().drawsNothing()) {
        throw UsageError("the GL driver is Mesa's no-op driver (GALLIUM_NOOP is set): it draws "
                         "nothing, so there is no image to write; unset GALLIUM_NOOP (parkfx "
                         "bench measures CPU times with it)");
    }
}

void configure(Settings& settings, const Preset& preset, const std::vector<std::string>& sets) {
    settings.applyPreset(preset);
    for (const std::string& s : sets) {
        settings.params().assign(s);
    }
}

void configure(Renderer& r, const Preset& preset, const std::vector<std::string>& sets) {
    configure(r.settings(), preset, sets);
}

void reportGlErrors(gl::Context& ctx) {
    ctx.debug().checkErrors();
    if (ctx.debug().errorCount() > 0) {
        std::string msg = "GL errors during rendering:";
        for (const std::string& m : ctx.debug().messages()) {
            msg += "\n  " + m;
        }
        throw RuntimeError(msg);
    }
}

void validateSettings(const Preset& preset, const std::vector<std::string>& sets) {
    Settings settings;
    configure(settings, preset, sets);
}

std::shared_ptr<const gl::ShaderFiles> shaderFiles(const std::string& dir) {
    if (dir.empty()) {
        return std::make_shared<gl::MemoryShaderFiles>(embeddedShaders(), "the built-in shaders");
    }
    return std::make_shared<gl::DirectoryShaderFiles>(dir);
}

int runRender(const Options& o) {
    const Preset preset = findPreset(o.preset);
    validateSettings(preset, o.sets);
    checkWritable(o.output, "output file");
    auto files = shaderFiles(o.shaderDir);
    auto ctx = gl::HeadlessContext::create({o.glDebug});
    printDriverNotes(*ctx);
    requireDrawingDriver(*ctx);
    const Size2 size = o.size.value_or(kDefaultSize);
    gl::checkTargetSize(ctx->info(), {size.width, size.height}, "--size");
    // The park of the preset and --set is made while the programs compile.
    Renderer r(*ctx, files, StartUp::ProgramsAndPark,
               [&](Settings& s) { configure(s, preset, o.sets); });
    renderFrames(r, o, preset, size, o.frames.value_or(preset.frames));
    savePng(o.output, r.readOutput());
    std::cout << o.output << "\n";
    if (!o.dumpTargets.empty()) {
        for (const auto& p : r.dumpTargets(o.dumpTargets)) {
            std::cout << p.string() << "\n";
        }
    }
    reportGlErrors(*ctx);
    return kExitOk;
}

int runGallery(const Options& o) {
    const auto& presets = builtinPresets();
    for (const Preset& p : presets) {
        validateSettings(p, o.sets);
    }
    auto files = shaderFiles(o.shaderDir);
    auto ctx = gl::HeadlessContext::create({true});
    printDriverNotes(*ctx);
    requireDrawingDriver(*ctx);
    const Size2 size = o.size.value_or(kDefaultSize);
    gl::checkTargetSize(ctx->info(), {size.width, size.height}, "--size");
    // The first preset's park (every preset's, unless a preset or --set changes scene.*).
    Renderer r(*ctx, files, StartUp::ProgramsAndPark,
               [&](Settings& s) { configure(s, presets.front(), o.sets); });
    std::cout << "gallery: rendering " << presets.size() << " presets at " << size.width << "x"
              << size.height << " on " << ctx->info().renderer << "\n";
    for (const Preset& p : presets) {
        configure(r, p, o.sets);
        renderFrames(r, o, p, size, p.frames);
        const std::filesystem::path file = std::filesystem::path(o.output) / (p.name + ".png");
        savePng(file, r.readOutput());
        std::cout << "  " << file.string() << "\n";
    }
    reportGlErrors(*ctx);
    return kExitOk;
}

int runList(const Options& o) {
    Settings settings;
    if (o.listJson) {
        nlohmann::json j;
        for (const Preset& p : builtinPresets()) {
            j["presets"].push_back({{"name", p.name}, {"description", p.description}});
        }
        if (o.listParams) {
            for (const Param& p : settings.params().all()) {
                j["params"].push_back({{"key", p.key},
                                       {"allowed", p.allowed()},
                                       {"default", p.defaultText},
                                       {"unit", p.unit},
                                       {"help", p.help}});
            }
        }
        std::cout << j.dump(2) << "\n";
        return kExitOk;
    }
    std::cout << "Presets (parkfx render --preset NAME):\n";
    for (const Preset& p : builtinPresets()) {
        std::printf("  %-12s %s\n", p.name.c_str(), p.description.c_str());
    }
    if (!o.listParams) {
        std::cout << "\n'parkfx list --params' lists every parameter (--set key=value).\n";
        return kExitOk;
    }
    std::string group;
    for (const Param& p : settings.params().all()) {
        if (p.group != group) {
            group = p.group;
            std::cout << "\n[" << group << "]\n";
        }
        const std::string help = p.help + (p.unit.empty() ? "" : " (" + p.unit + ")");
        std::printf("  %-24s = %-16s %s\n  %-24s   allowed: %s\n", p.key.c_str(),
                    p.defaultText.c_str(), help.c_str(), "", p.allowed().c_str());
    }
    return kExitOk;
}

} // namespace pfx::cli
