// parkfx soak: a long headless run that proves nothing leaks.
//
// Frames are rendered in laps of 100. In every frame a few parameters take random values in
// their ranges and the camera moves; each lap has its own frame size (the targets are
// resized, once to 0x0, which draws nothing). Once a lap a "heavy" parameter changes as well
// (the park's seed and counts, the texture, shadow-map and cube-map sizes), which rebuilds
// what depends on it. At the end of each lap the preset is applied again at the base size
// and a checkpoint records the live GL objects of every type and the resident memory.
//
// Before the first lap a warm-up gives every choice and flag each of its values once, so the
// targets and program variants one mode needs exist; then the preset again and the start
// checkpoint. At no later checkpoint may a count be above where it started, programs and
// shaders excepted while the shader library is still growing (a combination of defines seen
// for the first time builds a variant, which is kept). The resident memory breathes by tens
// of MiB between laps (the heap, the driver's pools) and grows during the first quarter of
// the run; its floor, the least over the second half of the laps, may be at most
// kRssSlackMiB (or 5%) above its floor over the second quarter (runs of 8 laps or more).
// Anything else is a leak: the run fails (exit 1) naming what grew and when. GL errors fail
// it too.

#include "cli/Commands.h"
#include "common/FrontEnd.h"
#include "common/System.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/Rng.h"
#include "gl/Context.h"
#include "gl/LiveObjects.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "render/Settings.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace pfx::cli {
namespace {

constexpr int kLap = 100;
constexpr int kChangesPerFrame = 2;
constexpr Size2 kDefaultSoakSize{64, 48};
/// The resident memory's floor may rise this much from the second quarter of the laps to the
/// second half (the allocator's and the driver's pools breathe by more between single laps).
constexpr double kRssSlackMiB = 16.0;
constexpr double kRssSlackFraction = 0.05;

/// Every declared resource size at its smallest (key=value), so a lap costs little more
/// than its frames' pixels.
std::vector<std::string> smallestSizes(const ParamSet& params) {
    std::vector<std::string> sets;
    for (const Param& p : params.all()) {
        if (p.resourceSize) {
            sets.push_back(p.key + "=" + p.choices.front());
        }
    }
    return sets;
}

/// Left alone: pure GL state that allocates nothing, and together (wireframe lines sampled
/// with 16x anisotropic filtering) a frame of minutes on a software renderer.
bool leftAlone(const Param& p) {
    return p.key == "render.wireframe" || p.key == "scene.anisotropy";
}

/// Parameters that rebuild the park or a large texture: changed once a lap, not every frame.
bool heavy(const Param& p) {
    return p.rebuilds;
}

std::string number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

/// A random value of `p` inside what it allows, as text for Param::set. Resource sizes take
/// one of their two smallest values (the work stays small).
std::string randomValue(const Param& p, Rng& rng) {
    const auto component = [&] { return number(rng.range(float(p.min), float(p.max))); };
    switch (p.type) {
    case ParamType::Bool:
        return rng.integer(0, 1) != 0 ? "true" : "false";
    case ParamType::Int:
        return std::to_string(rng.integer(static_cast<int>(p.min), static_cast<int>(p.max)));
    case ParamType::Float:
        return component();
    case ParamType::Choice: {
        const int last = static_cast<int>(p.choices.size()) - 1;
        const int top = p.resourceSize ? std::min(last, 1) : last;
        return p.choices[static_cast<std::size_t>(rng.integer(0, top))];
    }
    case ParamType::Vec2:
        return component() + "," + component();
    case ParamType::Vec3:
        return component() + "," + component() + "," + component();
    case ParamType::Color:
        return number(rng.uniform()) + "," + number(rng.uniform()) + "," + number(rng.uniform());
    case ParamType::Text:
        break;
    }
    return p.toString();
}

struct Checkpoint {
    int frame = 0;
    gl::LiveCounts objects;
    std::size_t programsInLibrary = 0;
    double rssMiB = 0.0;
    double msPerFrame = 0.0;
    int rejected = 0; ///< random combinations the renderer refused (UsageError) so far
};

nlohmann::json toJson(const Checkpoint& c) {
    nlohmann::json objects = nlohmann::json::object();
    for (std::size_t t = 0; t < gl::kObjectTypeCount; ++t) {
        objects[std::string(gl::objectTypeName(static_cast<gl::ObjectType>(t)))] =
            c.objects.counts[t];
    }
    return {{"frame", c.frame},
            {"gl_objects", objects},
            {"gl_objects_total", c.objects.total()},
            {"programs_in_library", c.programsInLibrary},
            {"rss_mib", c.rssMiB},
            {"ms_per_frame", c.msPerFrame},
            {"rejected_settings", c.rejected}};
}

/// The GL objects that rose from `base` to `now`, empty if none did.
std::string growth(const Checkpoint& base, const Checkpoint& now) {
    std::string out;
    const bool libraryGrew = now.programsInLibrary != base.programsInLibrary;
    for (std::size_t t = 0; t < gl::kObjectTypeCount; ++t) {
        const auto type = static_cast<gl::ObjectType>(t);
        if (libraryGrew && (type == gl::ObjectType::Program || type == gl::ObjectType::Shader)) {
            continue; // a variant built for the first time
        }
        if (now.objects.counts[t] > base.objects.counts[t]) {
            out += std::string(out.empty() ? "" : "; ") + std::string(gl::objectTypeName(type)) +
                   " " + std::to_string(base.objects.counts[t]) + " -> " +
                   std::to_string(now.objects.counts[t]);
        }
    }
    return out;
}

/// The least resident memory over checkpoints [from, to): the floor the heap and the
/// driver's pools come back to between laps; a leak raises it.
double memoryFloor(const std::vector<Checkpoint>& c, std::size_t from, std::size_t to) {
    double floor = 0.0;
    for (std::size_t i = from; i < to; ++i) {
        floor = i == from ? c[i].rssMiB : std::min(floor, c[i].rssMiB);
    }
    return floor;
}

} // namespace

int runSoak(const app::Options& o) {
    using Clock = std::chrono::steady_clock;
    const Preset preset = findPreset(o.preset);
    std::vector<std::string> base = smallestSizes(Settings().params());
    base.insert(base.end(), o.sets.begin(), o.sets.end());
    app::validateSettings(preset, base);
    if (!o.benchJson.empty()) {
        checkWritable(o.benchJson, "--json file");
    }
    const int frames = o.frames.value_or(10000);
    const Size2 size = o.size.value_or(kDefaultSoakSize);
    const std::vector<glm::ivec2> lapSizes = {{size.width, size.height},
                                              {size.width * 2, size.height * 2},
                                              {size.width / 2 + 1, size.height / 2 + 1},
                                              {size.width + 13, size.height + 7},
                                              {0, 0},
                                              {1, 1}};

    auto ctx = gl::HeadlessContext::create(app::contextOptions(o, true));
    app::printDriverNotes(*ctx);
    for (const glm::ivec2 s : lapSizes) {
        gl::checkTargetSize(ctx->info(), s, "soak size");
    }
    Renderer r(*ctx, app::shaderFiles(o.shaderDir)); // its own scene settings: the park later
    app::configure(r, preset, base);

    std::vector<const Param*> everyFrame;
    std::vector<const Param*> oncePerLap;
    for (const Param& p : r.params().all()) {
        if (p.type == ParamType::Text || leftAlone(p)) {
            continue; // file paths (the bad-input tests cover them), and see leftAlone()
        }
        (heavy(p) ? oncePerLap : everyFrame).push_back(&p);
    }

    std::printf("parkfx soak: %s, %d frames in laps of %d from %dx%d, on %s\n", preset.name.c_str(),
                frames, kLap, size.width, size.height, ctx->info().summary().c_str());
    std::printf("  %8s %9s %10s %9s %9s %10s\n", "frame", "GL objs", "programs", "RSS MiB",
                "ms/frame", "rejected");

    // Warm-up: every value of every choice and flag, and the ends of every number's range,
    // so the targets and program variants that only one mode needs exist before the start.
    std::size_t widest = 2;
    for (const Param& p : r.params().all()) {
        if (p.type == ParamType::Choice) {
            widest = std::max(widest, p.choices.size());
        }
    }
    FrameInput warm;
    warm.size = lapSizes.front();
    warm.camera = presetCamera(preset);
    // First each choice takes its k-th value with the flags as the preset has them (every
    // technique on, in `all`); then every flag on, then every flag off.
    const auto warmFrame = [&](const std::string& what) {
        r.params().touch();
        const auto t0 = Clock::now();
        try {
            r.render(warm);
        } catch (const UsageError&) {
        }
        std::fprintf(stderr, "warm-up %s: %.0f ms\n", what.c_str(),
                     std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    };
    for (std::size_t k = 0; k < widest; ++k) {
        for (const Param& p : r.params().all()) {
            if (p.type == ParamType::Choice && !leftAlone(p)) {
                const std::size_t top = p.resourceSize ? 2 : p.choices.size();
                p.set(p.choices[k % std::min(top, p.choices.size())]);
            }
        }
        warmFrame("choices " + std::to_string(k));
    }
    for (const char* flag : {"true", "false"}) {
        for (const Param& p : r.params().all()) {
            if (p.type == ParamType::Bool && !leftAlone(p)) {
                p.set(flag);
            }
        }
        warmFrame(std::string("flags ") + flag);
    }
    // Then every number at the top of its range, and at the bottom (a blur radius above 0
    // makes the blur's targets, and so on).
    for (const bool top : {true, false}) {
        app::configure(r, preset, base);
        for (const Param& p : r.params().all()) {
            if (p.type == ParamType::Int) {
                p.set(std::to_string(static_cast<long long>(top ? p.max : p.min)));
            } else if (p.type == ParamType::Float) {
                p.set(number(top ? p.max : p.min));
            }
        }
        warmFrame(top ? "numbers at the top" : "numbers at the bottom");
    }
    app::configure(r, preset, base);
    r.render(warm);
    r.render(warm);
    std::vector<Checkpoint> checkpoints = {
        {0, gl::liveObjects(), r.shaders().size(), app::residentMiB(), 0.0, 0}};
    std::printf("  %8s %9ld %10zu %9.1f %9s %10s  (after the warm-up)\n", "start",
                checkpoints[0].objects.total(), checkpoints[0].programsInLibrary,
                checkpoints[0].rssMiB, "-", "-");

    Rng rng(0x5041524bu);
    const CameraPose home = presetCamera(preset);
    int rejected = 0;
    FrameInput in;
    in.dt = 1.0f / 60.0f;
    auto lapStart = Clock::now();
    for (int frame = 0; frame < frames; ++frame) {
        const int lap = frame / kLap;
        in.size = lapSizes[static_cast<std::size_t>(lap) % lapSizes.size()];
        in.time = static_cast<double>(frame) * in.dt;
        in.camera = home;
        in.camera.yaw += 30.0f * std::sin(0.01f * static_cast<float>(frame));
        in.camera.position.x += 2.0f * std::cos(0.013f * static_cast<float>(frame));
        try {
            if (frame % kLap == 0) {
                const Param& p = *oncePerLap[rng.next() % oncePerLap.size()];
                p.set(randomValue(p, rng));
            }
            for (int k = 0; k < kChangesPerFrame; ++k) {
                const Param& p = *everyFrame[rng.next() % everyFrame.size()];
                p.set(randomValue(p, rng));
            }
            r.params().touch();
            r.render(in);
        } catch (const UsageError&) {
            ++rejected; // a combination the renderer refuses (as the viewer shows it)
        }
        if ((frame + 1) % kLap != 0) {
            continue;
        }
        // Checkpoint: the preset again, at the base size.
        const double ms =
            std::chrono::duration<double, std::milli>(Clock::now() - lapStart).count() / kLap;
        app::configure(r, preset, base);
        in.size = lapSizes.front();
        in.camera = home;
        r.render(in);
        r.render(in);
        Checkpoint c{frame + 1, gl::liveObjects(), r.shaders().size(), app::residentMiB(),
                     ms,        rejected};
        std::printf("  %8d %9ld %10zu %9.1f %9.2f %10d\n", c.frame, c.objects.total(),
                    c.programsInLibrary, c.rssMiB, c.msPerFrame, c.rejected);
        std::fflush(stdout);
        checkpoints.push_back(c);
        lapStart = Clock::now();
    }
    app::reportGlErrors(*ctx);

    std::string failure;
    // Every checkpoint against the start: no GL object may have risen above it.
    for (std::size_t i = 1; i < checkpoints.size() && failure.empty(); ++i) {
        const std::string grew = growth(checkpoints[0], checkpoints[i]);
        if (!grew.empty()) {
            failure =
                "from the start to frame " + std::to_string(checkpoints[i].frame) + ": " + grew;
        }
    }
    // The memory's floor over the second half of the laps against its floor over the second
    // quarter: the first quarter is the heap's warm-up (it grows to its working size as the
    // laps meet each frame size and heavy setting), after that only a leak raises the floor.
    const std::size_t laps = checkpoints.size() - 1;
    bool memoryChecked = false;
    if (failure.empty() && laps >= 8) {
        memoryChecked = true;
        const std::size_t quarter = 1 + laps / 4;
        const std::size_t half = 1 + laps / 2;
        const double before = memoryFloor(checkpoints, quarter, half);
        const double after = memoryFloor(checkpoints, half, checkpoints.size());
        const double slack = std::max(kRssSlackMiB, kRssSlackFraction * before);
        if (before > 0.0 && after > before + slack) {
            failure = "the resident memory's floor rose from " + number(before) + " MiB (frames " +
                      std::to_string(checkpoints[quarter].frame) + " to " +
                      std::to_string(checkpoints[half - 1].frame) + ") to " + number(after) +
                      " MiB (allowed +" + number(slack) + ")";
        }
    }
    if (!o.benchJson.empty()) {
        nlohmann::json out = {{"renderer", ctx->info().summary()},
                              {"preset", preset.name},
                              {"frames", frames},
                              {"lap", kLap},
                              {"passed", failure.empty()},
                              {"memory_checked", memoryChecked},
                              {"checkpoints", nlohmann::json::array()}};
        for (const Checkpoint& c : checkpoints) {
            out["checkpoints"].push_back(toJson(c));
        }
        writeFile(o.benchJson, out.dump(2) + "\n", "--json file");
    }
    if (!failure.empty()) {
        throw RuntimeError("soak: something leaks, " + failure);
    }
    std::printf("soak passed: GL objects steady over %zu checkpoints; %s\n", checkpoints.size() - 1,
                memoryChecked ? "resident memory steady"
                              : "resident memory not judged (it needs at least 8 laps)");
    return kExitOk;
}

} // namespace pfx::cli
