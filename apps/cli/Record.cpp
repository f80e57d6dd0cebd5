// parkfx record: a preset rendered headless frame after frame at a fixed time step, the
// camera on a path, numbers moving through values, each frame piped to ffmpeg.

#include "cli/Commands.h"
#include "cli/VideoEncoder.h"

#include "common/FrontEnd.h"
#include "common/System.h"
#include "core/CameraPath.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/Paths.h"
#include "gl/Context.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "render/Settings.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace pfx::cli {
namespace {

constexpr Size2 kDefaultSize{640, 360};
constexpr double kDefaultSeconds = 4.0;
constexpr double kDefaultOrbitSeconds = 8.0;

/// The orbit's centre when none is given: where the view ray meets the ground's height
/// plus a metre, at most 30 m ahead (10 m for a camera looking up or level).
glm::vec3 defaultOrbitCentre(const CameraPose& pose) {
    const float drop = pose.position.y - 1.0f;
    const float down = -std::sin(pose.pitch * 0.017453292f);
    const float distance = down > 0.02f && drop > 0.0f ? std::min(drop / down, 30.0f) : 10.0f;
    return pointAhead(pose, distance);
}

/// "x,y,z": three finite numbers; UsageError naming `what` otherwise.
glm::vec3 parsePoint(const std::string& text, const std::string& what) {
    glm::vec3 p{0.0f};
    std::istringstream in(text);
    std::string item;
    int n = 0;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const float v = std::strtof(item.c_str(), &end);
        if (n >= 3 || item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) {
            n = -1;
            break;
        }
        p[n++] = v;
    }
    if (n != 3) {
        throw UsageError(what + ": '" + text + "' is not three finite numbers x,y,z (metres)");
    }
    return p;
}

/// --camera-path: still, orbit, orbit:x,y,z, tour, or a key file. `seconds` is the clip's
/// length when given (an orbit takes all of it for one turn).
CameraPath cameraPathFor(const std::string& spec, const Preset& preset, const CameraPose& start,
                         double seconds) {
    const std::string what = "--camera-path";
    if (spec.empty()) {
        return preset.tour.empty() ? CameraPath::still(start)
                                   : CameraPath::keys(preset.tour, preset.source);
    }
    if (spec == "still") {
        return CameraPath::still(start);
    }
    if (spec == "tour") {
        if (preset.tour.empty()) {
            throw UsageError(what + " tour: preset '" + preset.name +
                             "' has no tour; use still, orbit, orbit:x,y,z or a .json file "
                             "of keys");
        }
        return CameraPath::keys(preset.tour, preset.source);
    }
    const double orbitSeconds = seconds > 0.0 ? seconds : kDefaultOrbitSeconds;
    if (spec == "orbit") {
        return CameraPath::orbit(start, defaultOrbitCentre(start), orbitSeconds);
    }
    if (spec.rfind("orbit:", 0) == 0) {
        return CameraPath::orbit(start, parsePoint(spec.substr(6), what + " orbit:x,y,z"),
                                 orbitSeconds);
    }
    if (spec.size() > 5 && spec.ends_with(".json")) {
        return loadCameraPathFile(pathFromUtf8(spec));
    }
    throw UsageError(what + " '" + spec +
                     "' is not a camera path; allowed: still, orbit, orbit:x,y,z, tour (a "
                     "preset's), or a .json file of keys");
}

/// One --animate KEY=A:B[:C...]: the number goes through the values at even steps of the
/// clip, linearly between them.
struct Animation {
    std::string key;
    std::vector<double> values;
    bool integer = false;

    std::string at(double u) const {
        const double x = std::clamp(u, 0.0, 1.0) * static_cast<double>(values.size() - 1);
        const auto i = std::min(static_cast<std::size_t>(x), values.size() - 2);
        const double v = values[i] + (values[i + 1] - values[i]) * (x - static_cast<double>(i));
        std::ostringstream text;
        if (integer) {
            text << std::lround(v);
        } else {
            text.precision(9);
            text << v;
        }
        return text.str();
    }
};

std::vector<Animation> parseAnimations(const std::vector<std::string>& specs, const Preset& preset,
                                       const std::vector<std::string>& sets) {
    Settings settings;
    app::configure(settings, preset, sets);
    std::vector<Animation> out;
    for (const std::string& spec : specs) {
        const std::size_t eq = spec.find('=');
        if (eq == std::string::npos || eq == 0) {
            throw UsageError("--animate expects KEY=A:B[:C...], got '" + spec + "'");
        }
        Animation a;
        a.key = spec.substr(0, eq);
        const Param& p = settings.params().require(a.key);
        if (p.type != ParamType::Float && p.type != ParamType::Int) {
            throw UsageError("--animate " + a.key + ": only numbers can move; it is " +
                             p.allowed());
        }
        if (p.rebuilds) {
            throw UsageError("--animate " + a.key +
                             ": a change of it makes something again on the CPU, too slow "
                             "for every frame; set it with --set instead");
        }
        a.integer = p.type == ParamType::Int;
        std::string value;
        std::istringstream parts(spec.substr(eq + 1));
        while (std::getline(parts, value, ':')) {
            p.set(value); // throws, naming the key and its range
            a.values.push_back(std::stod(value));
        }
        if (a.values.size() < 2) {
            throw UsageError("--animate " + a.key + " needs at least two values A:B, got '" +
                             spec.substr(eq + 1) + "'");
        }
        for (const Animation& earlier : out) {
            if (earlier.key == a.key) {
                throw UsageError("--animate names " + a.key + " twice");
            }
        }
        out.push_back(std::move(a));
    }
    return out;
}

/// Ctrl-C or a TERM signal while recording: noted, so that the loop ends and the encoder's
/// destructor stops ffmpeg and removes what it had written (the signals' own ending would
/// leave it). The one piece of process-wide state here, as signals are process-wide.
volatile std::sig_atomic_t g_interrupted = 0;

class Interrupts {
public:
    Interrupts() {
        g_interrupted = 0;
        m_int = std::signal(SIGINT, note);
        m_term = std::signal(SIGTERM, note);
    }
    ~Interrupts() {
        std::signal(SIGINT, m_int);
        std::signal(SIGTERM, m_term);
    }
    Interrupts(const Interrupts&) = delete;
    Interrupts& operator=(const Interrupts&) = delete;
    bool happened() const { return g_interrupted != 0; }

private:
    static void note(int) { g_interrupted = 1; }
    using Handler = void (*)(int);
    Handler m_int;
    Handler m_term;
};

/// A bar on a terminal ("record [#####-----] 12/48 frames, 3 s left"), nothing otherwise.
class Progress {
public:
    explicit Progress(int total)
        : m_total(total), m_tty(app::stderrIsTerminal()),
          m_start(std::chrono::steady_clock::now()) {}
    void show(int done) const {
        if (!m_tty) {
            return;
        }
        constexpr int kWidth = 30;
        const int filled = done * kWidth / m_total;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
        const double left = done > 0 ? elapsed / done * (m_total - done) : 0.0;
        std::fprintf(stderr, "\rrecord [%s%s] %d/%d frames, %.0f s left   ",
                     std::string(static_cast<std::size_t>(filled), '#').c_str(),
                     std::string(static_cast<std::size_t>(kWidth - filled), '-').c_str(), done,
                     m_total, left);
        if (done == m_total) {
            std::fputc('\n', stderr);
        }
        std::fflush(stderr);
    }

private:
    int m_total;
    bool m_tty;
    std::chrono::steady_clock::time_point m_start;
};

} // namespace

int runRecord(const app::Options& o) {
    const Preset preset = findPreset(o.preset);
    app::validateSettings(preset, o.sets);
    const Size2 size = o.size.value_or(kDefaultSize);
    checkVideoName(o.output, size, "output file");
    const CameraPose start = o.camera ? *o.camera : presetCamera(preset);
    // --camera alone means a still camera there, not the preset's tour.
    const std::string spec = o.cameraPath.empty() && o.camera ? "still" : o.cameraPath;
    const CameraPath path = cameraPathFor(spec, preset, start, o.recordSeconds);
    const double seconds = o.recordSeconds > 0.0
                               ? o.recordSeconds
                               : (path.moves() ? path.duration() : kDefaultSeconds);
    const int frames = std::max(1, static_cast<int>(std::lround(seconds * o.recordFps)));
    checkVideoLength(o.output, size, frames);
    const std::vector<Animation> animations = parseAnimations(o.animate, preset, o.sets);
    (void)findFfmpeg(); // before any work: exit 1 with how to install it
    checkWritable(o.output, "output file");

    auto files = app::shaderFiles(o.shaderDir);
    auto ctx = gl::HeadlessContext::create(app::contextOptions(o, o.glDebug));
    app::printDriverNotes(*ctx);
    requireDrawingDriver(*ctx);
    gl::checkTargetSize(ctx->info(), {size.width, size.height}, "--size");
    Renderer r(*ctx, files, StartUp::ProgramsAndPark,
               [&](Settings& s) { app::configure(s, preset, o.sets); });

    // The handlers first: an interrupt from the moment ffmpeg runs is noted, not fatal.
    const Interrupts interrupts;
    VideoEncoder encoder(o.output, size, o.recordFps);
    const Progress progress(frames);
    FrameInput in;
    in.size = {size.width, size.height};
    in.dt = 1.0f / static_cast<float>(o.recordFps);
    for (int i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) / o.recordFps;
        const double u = frames > 1 ? static_cast<double>(i) / (frames - 1) : 0.0;
        for (const Animation& a : animations) {
            r.params().set(a.key, a.at(u));
        }
        in.time = t;
        in.camera = path.at(t);
        r.render(in);
        encoder.write(r.readOutput());
        progress.show(i + 1);
        if (interrupts.happened()) {
            // The encoder's destructor stops ffmpeg and removes its unfinished file.
            throw RuntimeError("record was interrupted after " + std::to_string(i + 1) + " of " +
                               std::to_string(frames) + " frames; nothing was written");
        }
    }
    encoder.finish();
    app::printCacheProblems(*ctx);
    app::reportGlErrors(*ctx);
    std::cout << o.output << " (" << frames << " frames, " << size.width << "x" << size.height
              << ", " << o.recordFps << " fps)\n";
    return kExitOk;
}

} // namespace pfx::cli
