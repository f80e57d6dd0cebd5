// The steps both front ends share around the Renderer: settings from a preset and --set,
// the shader sources, and the context's driver notes and GL errors reported.

#include "common/FrontEnd.h"
#include "common/System.h"

#include "common/CommandLine.h"
#include "core/Error.h"
#include "core/Paths.h"
#include "gl/Context.h"
#include "render/Embedded.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "render/Settings.h"

#include <cstdlib>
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

gl::ContextOptions contextOptions(const Options& o, bool debug) {
    gl::ContextOptions options;
    options.debug = debug;
    if (o.programCache) {
        options.programCache = cacheDir("programs");
    }
    if (o.textureCache) {
        options.textureCache = cacheDir("textures");
        if (!options.textureCache.empty()) {
            options.build = programBuild(programFile());
        }
    }
    return options;
}

std::filesystem::path cacheDir(const char* what) {
    if (const char* dir = std::getenv("PARKFX_CACHE_DIR"); dir != nullptr && *dir != '\0') {
        return pathFromUtf8(dir) / what;
    }
    const std::filesystem::path dir = userCacheDir();
    return dir.empty() ? dir : dir / what;
}

std::string programCacheSummary(const gl::Context& ctx, const Options& o) {
    if (const auto& cache = ctx.programCache()) {
        return cache->summary() + " in " + utf8(cache->dir());
    }
    if (!o.programCache) {
        return "off (--no-program-cache)";
    }
    if (!ctx.info().hasProgramBinary) {
        return "off: this driver offers no program binary format";
    }
    return "off: neither PARKFX_CACHE_DIR, XDG_CACHE_HOME nor HOME is set";
}

std::string textureCacheSummary(const gl::Context& ctx, const Options& o) {
    if (const auto& cache = ctx.textureCache()) {
        return cache->summary() + " in " + utf8(cache->dir());
    }
    if (!o.textureCache) {
        return "off (--no-texture-cache)";
    }
    if (programFile().empty()) {
        return "off: the program's own file cannot be found";
    }
    return "off: neither PARKFX_CACHE_DIR, XDG_CACHE_HOME nor HOME is set";
}

void printCacheProblems(const gl::Context& ctx) {
    if (const auto& cache = ctx.programCache(); cache && !cache->problem().empty()) {
        std::cerr << "parkfx: note: the program cache could not be written (" << cache->problem()
                  << "); programs are compiled at every start (--no-program-cache turns the "
                     "cache off)\n";
    }
    if (const auto& cache = ctx.textureCache(); cache && !cache->problem().empty()) {
        std::cerr << "parkfx: note: the texture cache could not be written (" << cache->problem()
                  << "); textures are made at every start (--no-texture-cache turns the "
                     "cache off)\n";
    }
}

std::shared_ptr<const gl::ShaderFiles> shaderFiles(const std::string& dir) {
    if (dir.empty()) {
        return std::make_shared<gl::MemoryShaderFiles>(embeddedShaders(), "the built-in shaders");
    }
    return std::make_shared<gl::DirectoryShaderFiles>(pathFromUtf8(dir));
}

} // namespace pfx::app
