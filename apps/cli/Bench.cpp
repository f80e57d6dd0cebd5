// parkfx bench: at each --size, warm-up, then N frames per preset; per pass the
// median and 95th percentile of the GPU timer results, the CPU time per frame,
// the draw calls; start-up times; a table on stdout and JSON on request.
// At each size the limit reference (render/LimitReference.h) first measures the
// GPU's fetch and fill rates, and every full-screen pass is set against the
// least time its work needs at those rates (measured / limit).
// parkfx bench --compare OLD NEW prints NEW/OLD ratios of entries of the same
// name and size (an older file's entries have its one top-level size).

#include "cli/Commands.h"

#include "common/FrontEnd.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/Paths.h"
#include "gl/Context.h"
#include "gl/GpuTimer.h"
#include "render/LimitReference.h"
#include "render/Presets.h"
#include "render/Renderer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

namespace pfx::cli {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

nlohmann::json summary(std::vector<double> v) {
    if (v.empty()) {
        return {{"median", nullptr}, {"p95", nullptr}, {"samples", 0}};
    }
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) {
        return v[std::min(v.size() - 1,
                          static_cast<std::size_t>(q * static_cast<double>(v.size())))];
    };
    return {{"median", at(0.5)}, {"p95", at(0.95)}, {"samples", v.size()}};
}

std::string today() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof(buf), "%Y-%m-%d", std::gmtime(&t));
    return buf;
}

nlohmann::json loadJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        throw UsageError("bench --compare: cannot read '" + path + "'");
    }
    nlohmann::json f;
    try {
        f = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw UsageError("bench --compare: '" + path + "' is not valid JSON (" + e.what() + ")");
    }
    const auto named = [](const nlohmann::json& e) {
        return e.is_object() && e.contains("name") && e["name"].is_string();
    };
    const auto entry = [&named](const nlohmann::json& e) {
        return named(e) && e.contains("passes") && e["passes"].is_array() &&
               std::all_of(e["passes"].begin(), e["passes"].end(), named);
    };
    if (!f.is_object() || !f.contains("presets") || !f["presets"].is_array() ||
        !std::all_of(f["presets"].begin(), f["presets"].end(), entry)) {
        throw UsageError("bench --compare: '" + path +
                         "' is not parkfx bench JSON (a \"presets\" list of entries, each with a "
                         "\"name\" and its \"passes\")");
    }
    return f;
}

std::string rendererOf(const nlohmann::json& file) {
    return file.contains("renderer") && file["renderer"].is_string()
               ? file["renderer"].get<std::string>()
               : "?";
}

/// The median of `entry`'s timing `key` (-1 when it has none).
double medianOf(const nlohmann::json& entry, const char* key) {
    if (!entry.is_object() || !entry.contains(key)) {
        return -1.0;
    }
    const nlohmann::json& j = entry[key];
    return j.is_object() && j.contains("median") && j["median"].is_number()
               ? j["median"].get<double>()
               : -1.0;
}

nlohmann::json sizeJson(Size2 s) {
    return {s.width, s.height};
}

std::string sizeText(const nlohmann::json& size) {
    if (!size.is_array() || size.size() != 2 || !size[0].is_number() || !size[1].is_number()) {
        return "?";
    }
    return std::to_string(size[0].get<int>()) + "x" + std::to_string(size[1].get<int>());
}

/// The size `entry` of `file` was measured at: its own, else its file's (older
/// files measured every entry at their one size); null when neither says.
nlohmann::json entrySize(const nlohmann::json& file, const nlohmann::json& entry) {
    if (entry.contains("size")) {
        return entry["size"];
    }
    return file.contains("size") ? file["size"] : nlohmann::json();
}

int compare(const app::Options& o) {
    const nlohmann::json a = loadJson(o.compare[0]);
    const nlohmann::json b = loadJson(o.compare[1]);
    const auto names = [](const nlohmann::json& file) {
        std::string out;
        for (const auto& e : file["presets"]) {
            out += (out.empty() ? "" : ", ") + e.value("name", std::string("?")) + " " +
                   sizeText(entrySize(file, e));
        }
        return out.empty() ? std::string("none") : out;
    };
    // An entry of `a` for `pb`: the same name at the same size (an entry without a size
    // matches any).
    const auto counterpart = [&a, &b](const nlohmann::json& pb) {
        const nlohmann::json sizeB = entrySize(b, pb);
        return std::find_if(a["presets"].begin(), a["presets"].end(), [&](const auto& x) {
            const nlohmann::json sizeA = entrySize(a, x);
            return x["name"] == pb["name"] &&
                   (sizeA.is_null() || sizeB.is_null() || sizeA == sizeB);
        });
    };
    if (std::none_of(b["presets"].begin(), b["presets"].end(),
                     [&](const auto& pb) { return counterpart(pb) != a["presets"].end(); })) {
        throw UsageError("bench --compare: no preset at the same size is in both files (old: " +
                         names(a) + "; new: " + names(b) + ")");
    }
    std::printf("old: %s (%s)\nnew: %s (%s)\n\n", o.compare[0].c_str(), rendererOf(a).c_str(),
                o.compare[1].c_str(), rendererOf(b).c_str());
    std::printf("%-14s %-10s %-22s %10s %10s %8s\n", "preset", "size", "pass", "old ms", "new ms",
                "new/old");
    for (const auto& pb : b["presets"]) {
        const nlohmann::json sizeB = entrySize(b, pb);
        const auto pa = counterpart(pb);
        if (pa == a["presets"].end()) {
            continue;
        }
        const std::string size = sizeText(sizeB.is_null() ? entrySize(a, *pa) : sizeB);
        const auto row = [&](const std::string& pass, double old, double now) {
            if (old > 0 && now >= 0) {
                std::printf("%-14s %-10s %-22s %10.3f %10.3f %8.2f\n",
                            pb["name"].get<std::string>().c_str(), size.c_str(), pass.c_str(), old,
                            now, now / old);
            }
        };
        for (const auto& passB : pb["passes"]) {
            for (const auto& passA : (*pa)["passes"]) {
                if (passA["name"] == passB["name"]) {
                    row(passB["name"].get<std::string>(), medianOf(passA, "gpu_ms"),
                        medianOf(passB, "gpu_ms"));
                }
            }
        }
        row("(cpu frame)", medianOf(*pa, "cpu_ms"), medianOf(pb, "cpu_ms"));
        row("(gpu frame)", medianOf(*pa, "gpu_frame_ms"), medianOf(pb, "gpu_frame_ms"));
    }
    return kExitOk;
}

/// A number for the JSON; null when it is not finite (not measured).
nlohmann::json numberOrNull(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

/// `v` with `decimals` for the tables; "-" when it is not finite.
std::string fixed(double v, int decimals) {
    if (!std::isfinite(v)) {
        return "-";
    }
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
    return buf;
}

/// The rates as JSON objects by format name, and as text (`fetch` and `fill` lists).
struct RatesText {
    nlohmann::json fetch = nlohmann::json::object();
    nlohmann::json fill = nlohmann::json::object();
    std::string fetchText;
    std::string fillText;
};

RatesText ratesText(const limits::Rates& rates) {
    RatesText t;
    for (const TexelFormat f : limits::kTexelFormats) {
        const std::string name(limits::name(f));
        t.fetch[name] = numberOrNull(rates.fetch(f));
        const char* sep = t.fetchText.empty() ? "" : ", ";
        t.fetchText += sep + name + " " + fixed(rates.fetch(f), 3);
        if (!limits::filtered(f) && rates.fill(f) > 0.0) { // a filtered read's target is its
                                                           // stored format
            t.fill[name] = numberOrNull(rates.fill(f));
            t.fillText +=
                std::string(t.fillText.empty() ? "" : ", ") + name + " " + fixed(rates.fill(f), 3);
        }
    }
    return t;
}

/// Prints the rates (and those of the compute passes, when measured) and returns them as
/// the JSON's "limits" entry.
nlohmann::json reportRates(const limits::Rates& rates, const limits::Rates* compute, Size2 size,
                           int repetitions, double ms) {
    const RatesText raster = ratesText(rates);
    std::printf(
        "\nlimit reference %dx%d: fetch %s taps/ns; fill %s px/ns (median of %d, %.0f ms)\n",
        size.width, size.height, raster.fetchText.c_str(), raster.fillText.c_str(), repetitions,
        ms);
    nlohmann::json out = {
        {"size", sizeJson(size)},        {"fetch_taps_per_ns", raster.fetch},
        {"fill_px_per_ns", raster.fill}, {"fetch_taps_per_pixel", LimitReference::kTaps},
        {"repetitions", repetitions},    {"measure_ms", ms}};
    if (compute != nullptr) {
        const RatesText c = ratesText(*compute);
        std::printf("the same in compute passes: fetch %s taps/ns; fill %s px/ns\n",
                    c.fetchText.c_str(), c.fillText.c_str());
        out["compute"] = {{"fetch_taps_per_ns", c.fetch}, {"fill_px_per_ns", c.fill}};
    }
    return out;
}

/// The full-screen passes of the last frame set against `rates`: a table, and the
/// JSON's "fullscreen" list. `measured`: each pass's median GPU ms.
nlohmann::json reportLimits(const Renderer& r, const std::map<std::string, double>& measured,
                            const limits::Rates& rates, const limits::Rates* compute) {
    nlohmann::json out = nlohmann::json::array();
    // The compute limit: the same work at the compute passes' rates (their raster rate
    // where they have none, a depth target's fill).
    const std::optional<limits::Rates> computeRates =
        compute != nullptr ? std::optional(limits::merged(*compute, rates)) : std::nullopt;
    std::printf("  %-24s %10s %10s %11s %8s%s\n", "full-screen pass", "taps/px", "limit ms",
                "measured ms", "ratio", computeRates ? "  compute limit ms" : "");
    for (auto& [name, draws] : r.fullscreenWork()) {
        if (draws.empty()) {
            continue;
        }
        const auto m = measured.find(name);
        const limits::PassLimit p = limits::passLimit(
            name, draws, rates, m == measured.end() ? limits::kUnknown : m->second);
        const double computeMs =
            computeRates ? limits::limitMs(p.draws, *computeRates) : limits::kUnknown;
        std::printf("  %-24s %10.1f %10s %11s %8s%s\n", p.name.c_str(), p.tapsPerPixel,
                    fixed(p.limitMs, 3).c_str(), fixed(p.measuredMs, 3).c_str(),
                    fixed(p.ratio, 2).c_str(),
                    computeRates ? ("  " + fixed(computeMs, 3)).c_str() : "");
        nlohmann::json drawsJson = nlohmann::json::array();
        for (const FullscreenWork& w : p.draws) {
            const double tapsPerPixel = limits::tapsPerPixel(w);
            const double limit = limits::limitMs(w, rates);
            if (p.draws.size() > 1) {
                std::printf("    %-22s %10.1f %10s\n", w.what.c_str(), tapsPerPixel,
                            fixed(limit, 3).c_str());
            }
            nlohmann::json taps = nlohmann::json::object();
            for (const auto& [format, n] : w.taps) {
                taps[std::string(limits::name(format))] = n;
            }
            drawsJson.push_back({{"what", w.what},
                                 {"pixels", w.pixels},
                                 {"target", std::string(limits::name(w.target))},
                                 {"taps", taps},
                                 {"taps_per_pixel", tapsPerPixel},
                                 {"limit_ms", numberOrNull(limit)}});
        }
        out.push_back({{"name", p.name},
                       {"taps_per_pixel", p.tapsPerPixel},
                       {"limit_ms", numberOrNull(p.limitMs)},
                       {"measured_ms", numberOrNull(p.measuredMs)},
                       {"ratio", numberOrNull(p.ratio)},
                       {"draws", drawsJson}});
        if (computeRates) {
            out.back()["compute_limit_ms"] = numberOrNull(computeMs);
        }
    }
    if (out.empty()) {
        std::printf("  (no full-screen pass reports its work)\n");
    }
    return out;
}

/// One measured configuration: a preset, extra --set values, a label.
struct BenchRun {
    const Preset* preset = nullptr;
    std::vector<std::string> sets;
    std::string label;
};

std::vector<BenchRun> benchRuns(const std::vector<Preset>& presets, const app::Options& o) {
    std::vector<BenchRun> runs;
    std::vector<std::string> keys;
    std::vector<std::string> values;
    if (!o.sweep.empty()) {
        const std::size_t eq = o.sweep.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 >= o.sweep.size()) {
            throw UsageError("--sweep expects KEY[+KEY]=V1,V2,..., got '" + o.sweep + "'");
        }
        keys = app::splitOn(o.sweep.substr(0, eq), '+');
        values = app::splitOn(o.sweep.substr(eq + 1), ',');
    }
    for (const Preset& p : presets) {
        if (values.empty()) {
            runs.push_back({&p, o.sets, p.name});
            continue;
        }
        for (const std::string& v : values) {
            BenchRun run{&p, o.sets,
                         p.name + "[" + o.sweep.substr(0, o.sweep.find('=')) + "=" + v + "]"};
            for (const std::string& k : keys) {
                run.sets.push_back(k + "=" + v);
            }
            runs.push_back(std::move(run));
        }
    }
    return runs;
}

/// Start-up times, and the first frame's once it has been drawn.
struct Startup {
    Clock::time_point start;
    nlohmann::json ms;
    double excludedMs = 0.0; ///< time since `start` not spent on start-up (the limit reference)
    bool firstFrameDone = false;
};

/// Runs `run` at `size`: warm-up, then the measured frames; prints its block and
/// returns its JSON entry. `rates`: the limit reference at this size, if measured.
nlohmann::json measureRun(Renderer& r, const BenchRun& run, Size2 size, const app::Options& o,
                          Startup& startup, const limits::Rates* rates,
                          const limits::Rates* compute) {
    const int frames = o.frames.value_or(120);
    const Preset& p = *run.preset;
    r.applyPreset(p);
    for (const std::string& s : run.sets) {
        r.params().assign(s);
    }
    FrameInput in;
    in.size = {size.width, size.height};
    in.dt = 1.0f / 60.0f;
    in.camera = presetCamera(p);
    // Two frames on the GPU at most, as a window's swaps allow: every frame timed (the
    // timers' rings never fill) and the CPU's time not the driver's wait for room.
    gl::FramePacer pacer(2);
    const auto tf = Clock::now();
    for (int i = 0; i < std::max(o.warmup, 1); ++i) {
        in.time = static_cast<double>(i) * in.dt;
        r.render(in);
        pacer.frameSubmitted();
        if (!startup.firstFrameDone) {
            r.finishTimers();
            startup.ms["first_frame"] = msSince(tf);
            startup.ms["total_to_first_frame"] = msSince(startup.start) - startup.excludedMs;
            startup.firstFrameDone = true;
        }
    }
    r.finishTimers();
    r.keepTimerSamples(static_cast<std::size_t>(frames)); // room made before the frames
    r.takeTimerSamples(); // the warm-up's and an earlier run's results, passes and parts
    r.takePartSamples();
    std::vector<double> cpu;
    cpu.reserve(static_cast<std::size_t>(frames));
    for (int i = 0; i < frames; ++i) {
        in.time = static_cast<double>(o.warmup + i) * in.dt;
        r.render(in);
        cpu.push_back(r.frameStats().cpuMs);
        pacer.frameSubmitted();
    }
    r.finishTimers();
    nlohmann::json passes = nlohmann::json::array();
    std::map<std::string, double> passMedians;
    double gpuFrame = 0.0;
    std::vector<double> frameSums(static_cast<std::size_t>(frames), 0.0);
    bool perFrame = true;
    std::printf("\n%s, %dx%d\n  %-24s %10s %10s\n", run.label.c_str(), size.width, size.height,
                "pass", "median ms", "p95 ms");
    // The no-op driver answers timer queries with zeros: no GPU times, as without queries.
    const bool timed = !r.context().info().drawsNothing();
    for (auto& [name, samples] : r.takeTimerSamples()) {
        if (samples.empty() || !timed) {
            continue;
        }
        nlohmann::json s = summary(samples);
        const double median = s["median"].get<double>();
        // The frame's time: each frame's passes added up, then the median over the
        // frames, so that a pass made on some frames only (glass.update_every,
        // shadows.spot_update_every: near zero on the others) counts as often as it
        // runs. A pass without one result a frame makes it the sum of the medians.
        if (samples.size() == static_cast<std::size_t>(frames)) {
            for (std::size_t i = 0; i < samples.size(); ++i) {
                frameSums[i] += samples[i];
            }
        } else {
            perFrame = false;
        }
        gpuFrame += median;
        passMedians[name] = median;
        std::printf("  %-24s %10.3f %10.3f", name.c_str(), median, s["p95"].get<double>());
        if (samples.size() != static_cast<std::size_t>(frames)) {
            std::printf("  (timed on %zu of %d frames)", samples.size(), frames);
        }
        std::printf("\n");
        passes.push_back({{"name", name}, {"gpu_ms", s}});
    }
    nlohmann::json stats = nlohmann::json::object();
    for (const auto& [name, value] : r.stats()) {
        stats[name] = value;
        std::printf("  %-24s %10.0f\n", name.c_str(), value);
    }
    nlohmann::json parts = nlohmann::json::array();
    for (auto& [name, samples] : r.takePartSamples()) {
        if (samples.empty() || !timed) {
            continue;
        }
        const nlohmann::json s = summary(samples);
        const double median = s["median"].get<double>();
        std::printf("  %-24s %10.3f %10.3f  (part of a pass)\n", name.c_str(), median,
                    s["p95"].get<double>());
        parts.push_back({{"name", name}, {"gpu_ms", s}});
        // A part that reports the pixels it covered (or the texels it computed)
        // also gets its cost per pixel (texel).
        for (const auto& [count, perUnit] :
             {std::pair<std::string, std::string>{".covered_pixels", ".ns_per_pixel"},
              {".texels", ".ns_per_texel"}}) {
            const std::string key = name + count;
            if (stats.contains(key) && stats[key].get<double>() > 0.0) {
                const double ns = median * 1e6 / stats[key].get<double>();
                stats[name + perUnit] = ns;
                std::printf("  %-24s %10.3f\n", (name + perUnit).c_str(), ns);
            }
        }
    }
    // The mean too: with passes made every N frames it is the time a frame takes on
    // average (what the frame rate follows), where the median is that of the frames
    // most common.
    nlohmann::json gpuFrameJson = {
        {"median", passes.empty() ? nlohmann::json() : nlohmann::json(gpuFrame)}};
    if (perFrame && !passes.empty()) {
        gpuFrameJson = summary(frameSums);
        gpuFrame = gpuFrameJson["median"].get<double>();
        double total = 0.0;
        for (const double v : frameSums) {
            total += v;
        }
        gpuFrameJson["mean"] = total / static_cast<double>(frames);
    }
    const nlohmann::json cpuSummary = summary(cpu);
    const FrameStats& fs = r.frameStats();
    if (passes.empty()) {
        std::printf("  (no GPU times: %s)\n",
                    timed ? "this driver has no timer queries" : "this driver draws nothing");
    }
    if (!passes.empty()) {
        std::printf("  %-24s %10.3f\n", perFrame ? "(gpu frame)" : "(gpu frame, sum)", gpuFrame);
        if (gpuFrameJson.contains("mean")) {
            std::printf("  %-24s %10.3f\n", "(gpu frame, mean)",
                        gpuFrameJson["mean"].get<double>());
        }
    }
    std::printf("  %-24s %10.3f\n  %-24s %10d\n  %-24s %10d\n  %-24s %10d\n"
                "  %-24s %10lld\n",
                "(cpu frame)", cpuSummary["median"].get<double>(), "(draw calls)", fs.drawCalls,
                "(instances drawn)", fs.instancesDrawn, "(instances culled)", fs.instancesCulled,
                "(scene triangles)", fs.triangles);
    nlohmann::json entry = {{"name", run.label},
                            {"size", sizeJson(size)},
                            {"passes", passes},
                            {"parts", parts},
                            {"gpu_frame_ms", gpuFrameJson},
                            {"cpu_ms", cpuSummary},
                            {"draw_calls", fs.drawCalls},
                            {"instances_drawn", fs.instancesDrawn},
                            {"instances_culled", fs.instancesCulled},
                            {"triangles", fs.triangles},
                            {"stats", stats}};
    if (rates != nullptr) {
        entry["fullscreen"] = reportLimits(r, passMedians, *rates, compute);
    }
    return entry;
}

} // namespace

int runBench(const app::Options& o) {
    if (!o.compare.empty()) {
        return compare(o);
    }
    std::vector<Preset> presets;
    if (o.benchAllPresets) {
        presets = builtinPresets();
    } else {
        presets.push_back(findPreset(o.preset));
    }
    const std::vector<BenchRun> runs = benchRuns(presets, o);
    for (const BenchRun& run : runs) {
        app::validateSettings(*run.preset, run.sets);
    }
    if (!o.benchJson.empty()) {
        checkWritable(pathFromUtf8(o.benchJson),
                      "--json file"); // before minutes of measuring, not after
    }
    const std::vector<Size2> sizes =
        o.benchSizes.empty() ? std::vector<Size2>{{1920, 1080}} : o.benchSizes;
    const int frames = o.frames.value_or(120);

    const auto t0 = Clock::now();
    gl::ContextOptions contextOptions = app::contextOptions(o, false);
    contextOptions.newestVersion = true; // compute shaders for the limit reference
    auto ctx = gl::HeadlessContext::create(contextOptions);
    const double contextMs = msSince(t0);
    for (const Size2 size : sizes) {
        gl::checkTargetSize(ctx->info(), {size.width, size.height}, "--size");
    }
    // The park and its textures are made while the driver compiles the programs: "shaders"
    // is the rest of the renderer's start (starting the programs, then waiting for them).
    // A start with the first run's settings, as `render` and the viewer start with theirs.
    const BenchRun& first = runs.front();
    Renderer r(*ctx, app::shaderFiles(o.shaderDir), StartUp::ProgramsAndPark,
               [&first](Settings& s) { app::configure(s, *first.preset, first.sets); });
    const double parkMs = r.startUpTimes().parkMs;
    const double shadersMs = r.startUpTimes().programsMs - parkMs;

    nlohmann::json sizesJson = nlohmann::json::array();
    std::string sizesText;
    for (const Size2 size : sizes) {
        sizesJson.push_back(sizeJson(size));
        sizesText += (sizesText.empty() ? "" : ", ") + sizeText(sizeJson(size));
    }
    nlohmann::json out = {{"renderer", ctx->info().summary()},
                          {"context", ctx->kind()},
                          {"date", today()},
                          {"size", sizesJson[0]}, // the first; older readers know only this
                          {"sizes", sizesJson},
                          {"frames", frames},
                          {"warmup", o.warmup},
                          {"presets", nlohmann::json::array()}};
    std::printf("parkfx bench: %s, %s, %d warm-up + %d frames per preset\n",
                ctx->info().summary().c_str(), sizesText.c_str(), o.warmup, frames);

    const std::vector<std::string> notes = gl::driverNotes(ctx->info());
    out["notes"] = notes;
    for (const std::string& note : notes) {
        std::printf("note: %s\n", note.c_str());
    }
    const bool measureLimits =
        o.benchLimits && ctx->info().hasTimerQuery && !ctx->info().drawsNothing();
    if (o.benchLimits && !measureLimits) {
        std::printf("note: no limit reference: it is timed with timer queries%s\n",
                    ctx->info().drawsNothing() ? " of a driver that draws" : "");
    }
    Startup startup{t0, {{"context", contextMs}, {"shaders", shadersMs}, {"park", parkMs}}};
    std::optional<LimitReference> reference;
    if (measureLimits) {
        out["limits"] = nlohmann::json::array();
    }
    for (const Size2 size : sizes) {
        std::optional<limits::Rates> rates;
        std::optional<limits::Rates> computeRates;
        if (measureLimits) {
            const auto tl = Clock::now();
            if (!reference) {
                reference.emplace(r.shaders(), ctx->info());
            }
            rates = reference->measure({size.width, size.height});
            const double ms = msSince(tl);
            startup.excludedMs += ms;
            if (reference->hasCompute()) {
                computeRates = reference->measureCompute({size.width, size.height});
            }
            const double allMs = msSince(tl);
            startup.excludedMs += allMs - ms;
            out["limits"].push_back(reportRates(*rates, computeRates ? &*computeRates : nullptr,
                                                size, reference->repetitions(), allMs));
        }
        for (const BenchRun& run : runs) {
            out["presets"].push_back(measureRun(r, run, size, o, startup, rates ? &*rates : nullptr,
                                                computeRates ? &*computeRates : nullptr));
        }
    }
    out["startup_ms"] = startup.ms;
    out["program_cache"] = app::programCacheSummary(*ctx, o);
    out["texture_cache"] = app::textureCacheSummary(*ctx, o);
    const nlohmann::json& startupMs = startup.ms;
    std::printf("\nstart-up: context %.1f ms, renderer and shaders %.1f ms, park and textures "
                "%.1f ms (made while the shaders compiled), first frame %.1f ms; %.1f ms to the "
                "first frame\n",
                startupMs["context"].get<double>(), startupMs["shaders"].get<double>(),
                startupMs["park"].get<double>(), startupMs.value("first_frame", 0.0),
                startupMs.value("total_to_first_frame", 0.0));
    std::printf("program cache: %s\n", out["program_cache"].get<std::string>().c_str());
    std::printf("texture cache: %s\n", out["texture_cache"].get<std::string>().c_str());
    app::printCacheProblems(*ctx);
    if (!o.benchJson.empty()) {
        writeFile(pathFromUtf8(o.benchJson), out.dump(2) + "\n", "--json file");
        std::printf("wrote %s\n", o.benchJson.c_str());
    }
    return kExitOk;
}

} // namespace pfx::cli
