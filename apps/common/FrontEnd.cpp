// The steps both front ends share around the Renderer: settings from a preset and --set,
// the shader sources, and the context's driver notes and GL errors reported.

#include "common/FrontEnd.h"

#include "core/Error.h"
#include "gl/Context.h"
#include "render/Embedded.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "render/Settings.h"

#include <iostream>

namespace pfx::app {

void printDriverNotes(const gl::Context& ctx) {
    for (const std::string& note : gl::driverNotes(ctx.info())) {
        std::cerr << "parkfx: note: " << note << "\n";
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

} // namespace pfx::app
