// parkfx render | gallery | list: headless rendering through the same
// Renderer as the viewer, on an EGL context.

#include "cli/Commands.h"

#include "common/FrontEnd.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/Paths.h"
#include "gl/Context.h"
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

CameraPose cameraFor(const app::Options& o, const Preset& preset) {
    return o.camera ? *o.camera : presetCamera(preset);
}

/// Renders `frames` frames at a fixed time step.
void renderFrames(Renderer& r, const app::Options& o, const Preset& preset, Size2 size,
                  int frames) {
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

void requireDrawingDriver(const gl::Context& ctx) {
    if (ctx.info().drawsNothing()) {
        throw UsageError("the GL driver is Mesa's no-op driver (GALLIUM_NOOP is set): it draws "
                         "nothing, so there is no image to write; unset GALLIUM_NOOP (parkfx "
                         "bench measures CPU times with it)");
    }
}

int runRender(const app::Options& o) {
    const Preset preset = findPreset(o.preset);
    app::validateSettings(preset, o.sets);
    const std::filesystem::path output = pathFromUtf8(o.output);
    checkWritable(output, "output file");
    checkPngName(output, "output file");
    auto files = app::shaderFiles(o.shaderDir);
    auto ctx = gl::HeadlessContext::create(app::contextOptions(o, o.glDebug));
    app::printDriverNotes(*ctx);
    requireDrawingDriver(*ctx);
    const Size2 size = o.size.value_or(kDefaultSize);
    gl::checkTargetSize(ctx->info(), {size.width, size.height}, "--size");
    // The park of the preset and --set is made while the programs compile.
    Renderer r(*ctx, files, StartUp::ProgramsAndPark,
               [&](Settings& s) { app::configure(s, preset, o.sets); });
    renderFrames(r, o, preset, size, o.frames.value_or(preset.frames));
    savePng(output, r.readOutput());
    std::cout << o.output << "\n";
    if (!o.dumpTargets.empty()) {
        for (const auto& p : r.dumpTargets(pathFromUtf8(o.dumpTargets))) {
            std::cout << utf8(p) << "\n";
        }
    }
    app::printCacheProblems(*ctx);
    app::reportGlErrors(*ctx);
    return kExitOk;
}

int runGallery(const app::Options& o) {
    const auto& presets = builtinPresets();
    for (const Preset& p : presets) {
        app::validateSettings(p, o.sets);
    }
    auto files = app::shaderFiles(o.shaderDir);
    auto ctx = gl::HeadlessContext::create(app::contextOptions(o, true));
    app::printDriverNotes(*ctx);
    requireDrawingDriver(*ctx);
    const Size2 size = o.size.value_or(kDefaultSize);
    gl::checkTargetSize(ctx->info(), {size.width, size.height}, "--size");
    // The first preset's park (every preset's, unless a preset or --set changes scene.*).
    Renderer r(*ctx, files, StartUp::ProgramsAndPark,
               [&](Settings& s) { app::configure(s, presets.front(), o.sets); });
    std::cout << "gallery: rendering " << presets.size() << " presets at " << size.width << "x"
              << size.height << " on " << ctx->info().renderer << "\n";
    for (const Preset& p : presets) {
        app::configure(r, p, o.sets);
        renderFrames(r, o, p, size, p.frames);
        const std::filesystem::path file = pathFromUtf8(o.output) / (p.name + ".png");
        savePng(file, r.readOutput());
        std::cout << "  " << utf8(file) << "\n";
    }
    app::printCacheProblems(*ctx);
    app::reportGlErrors(*ctx);
    return kExitOk;
}

int runList(const app::Options& o) {
    Settings settings;
    if (o.listJson) {
        nlohmann::json j;
        for (const Preset& p : builtinPresets()) {
            j["presets"].push_back(
                {{"name", p.name}, {"description", p.description}, {"frames", p.frames}});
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
