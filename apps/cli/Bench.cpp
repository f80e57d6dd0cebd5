// parkfx bench: warm-up, then N frames per preset; per pass the median and
// 95th percentile of the GPU timer results, the CPU time per frame, the draw
// calls; start-up times; a table on stdout and JSON on request.
// parkfx bench --compare OLD NEW prints NEW/OLD ratios.

#include "cli/Commands.h"

#include "core/Error.h"
#include "gl/Context.h"
#include "render/Presets.h"
#include "render/Renderer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>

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
        return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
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
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw UsageError("bench --compare: '" + path + "' is not valid JSON (" + e.what() + ")");
    }
}

double medianOf(const nlohmann::json& j) {
    return j.contains("median") && j["median"].is_number() ? j["median"].get<double>() : -1.0;
}

int compare(const Options& o) {
    const nlohmann::json a = loadJson(o.compare[0]);
    const nlohmann::json b = loadJson(o.compare[1]);
    if (!a.contains("presets") || !b.contains("presets")) {
        throw UsageError("bench --compare: both files must be parkfx bench JSON (a \"presets\" list)");
    }
    std::printf("old: %s (%s)\nnew: %s (%s)\n\n", o.compare[0].c_str(),
                a.value("renderer", "?").c_str(), o.compare[1].c_str(),
                b.value("renderer", "?").c_str());
    std::printf("%-14s %-22s %10s %10s %8s\n", "preset", "pass", "old ms", "new ms", "new/old");
    for (const auto& pb : b["presets"]) {
        const auto pa = std::find_if(a["presets"].begin(), a["presets"].end(),
                                     [&](const auto& x) { return x["name"] == pb["name"]; });
        if (pa == a["presets"].end()) {
            continue;
        }
        const auto row = [&](const std::string& pass, double old, double now) {
            if (old > 0 && now >= 0) {
                std::printf("%-14s %-22s %10.3f %10.3f %8.2f\n",
                            pb["name"].get<std::string>().c_str(), pass.c_str(), old, now,
                            now / old);
            }
        };
        for (const auto& passB : pb["passes"]) {
            for (const auto& passA : (*pa)["passes"]) {
                if (passA["name"] == passB["name"]) {
                    row(passB["name"].get<std::string>(), medianOf(passA["gpu_ms"]),
                        medianOf(passB["gpu_ms"]));
                }
            }
        }
        row("(cpu frame)", medianOf((*pa)["cpu_ms"]), medianOf(pb["cpu_ms"]));
        row("(gpu frame)", medianOf((*pa)["gpu_frame_ms"]), medianOf(pb["gpu_frame_ms"]));
    }
    return kExitOk;
}

/// One measured configuration: a preset, extra --set values, a label.
struct BenchRun {
    const Preset* preset = nullptr;
    std::vector<std::string> sets;
    std::string label;
};

std::vector<std::string> splitOn(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t pos = s.find(sep, start);
        out.push_back(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
        if (pos == std::string::npos) {
            return out;
        }
        start = pos + 1;
    }
}

std::vector<BenchRun> benchRuns(const std::vector<Preset>& presets, const Options& o) {
    std::vector<BenchRun> runs;
    std::vector<std::string> keys;
    std::vector<std::string> values;
    if (!o.sweep.empty()) {
        const std::size_t eq = o.sweep.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 >= o.sweep.size()) {
            throw UsageError("--sweep expects KEY[+KEY]=V1,V2,..., got '" + o.sweep + "'");
        }
        keys = splitOn(o.sweep.substr(0, eq), '+');
        values = splitOn(o.sweep.substr(eq + 1), ',');
    }
    for (const Preset& p : presets) {
        if (values.empty()) {
            runs.push_back({&p, o.sets, p.name});
            continue;
        }
        for (const std::string& v : values) {
            BenchRun run{&p, o.sets, p.name + "[" + o.sweep.substr(0, o.sweep.find('=')) + "=" + v + "]"};
            for (const std::string& k : keys) {
                run.sets.push_back(k + "=" + v);
            }
            runs.push_back(std::move(run));
        }
    }
    return runs;
}

} // namespace

int runBench(const Options& o) {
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
        validateSettings(*run.preset, run.sets);
    }
    const Size2 size = o.size.value_or(Size2{1920, 1080});
    const int frames = o.frames.value_or(120);

    const auto t0 = Clock::now();
    auto ctx = gl::HeadlessContext::create({false});
    const double contextMs = msSince(t0);
    gl::checkTargetSize(ctx->info(), {size.width, size.height}, "--size");
    const auto t1 = Clock::now();
    Renderer r(*ctx, shaderFiles(o.shaderDir));
    const double shadersMs = msSince(t1);
    const auto t2 = Clock::now();
    r.prepare(); // the park and its textures
    const double parkMs = msSince(t2);

    nlohmann::json out = {{"renderer", ctx->info().summary()},
                          {"context", ctx->kind()},
                          {"date", today()},
                          {"size", {size.width, size.height}},
                          {"frames", frames},
                          {"warmup", o.warmup},
                          {"startup_ms",
                           {{"context", contextMs}, {"shaders", shadersMs}, {"park", parkMs}}},
                          {"presets", nlohmann::json::array()}};
    std::printf("parkfx bench: %s, %dx%d, %d warm-up + %d frames per preset\n",
                ctx->info().summary().c_str(), size.width, size.height, o.warmup, frames);

    FrameInput in;
    in.size = {size.width, size.height};
    in.dt = 1.0f / 60.0f;
    bool first = true;
    for (const BenchRun& run : runs) {
        const Preset& p = *run.preset;
        r.applyPreset(p);
        for (const std::string& s : run.sets) {
            r.params().assign(s);
        }
        in.camera = presetCamera(p);
        const auto tf = Clock::now();
        for (int i = 0; i < std::max(o.warmup, 1); ++i) {
            in.time = static_cast<double>(i) * in.dt;
            r.render(in);
            if (first && i == 0) {
                r.finishTimers();
                out["startup_ms"]["first_frame"] = msSince(tf);
                out["startup_ms"]["total_to_first_frame"] = msSince(t0);
                first = false;
            }
        }
        r.finishTimers();
        r.takeTimerSamples();
        std::vector<double> cpu;
        for (int i = 0; i < frames; ++i) {
            in.time = static_cast<double>(o.warmup + i) * in.dt;
            r.render(in);
            cpu.push_back(r.frameStats().cpuMs);
        }
        r.finishTimers();
        nlohmann::json passes = nlohmann::json::array();
        double gpuFrame = 0.0;
        std::printf("\n%s\n  %-24s %10s %10s\n", run.label.c_str(), "pass", "median ms",
                    "p95 ms");
        for (auto& [name, samples] : r.takeTimerSamples()) {
            if (samples.empty()) {
                continue;
            }
            nlohmann::json s = summary(samples);
            gpuFrame += s["median"].get<double>();
            std::printf("  %-24s %10.3f %10.3f\n", name.c_str(), s["median"].get<double>(),
                        s["p95"].get<double>());
            passes.push_back({{"name", name}, {"gpu_ms", s}});
        }
        nlohmann::json stats = nlohmann::json::object();
        for (const Effect* e : r.enabledEffects()) {
            for (const auto& [name, value] : e->stats()) {
                stats[name] = value;
                std::printf("  %-24s %10.0f\n", name.c_str(), value);
            }
        }
        nlohmann::json parts = nlohmann::json::array();
        for (auto& [name, samples] : r.takePartSamples()) {
            if (samples.empty()) {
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
        const nlohmann::json cpuSummary = summary(cpu);
        std::printf("  %-24s %10.3f\n  %-24s %10.3f\n  %-24s %10d\n", "(gpu frame, sum)", gpuFrame,
                    "(cpu frame)", cpuSummary["median"].get<double>(), "(draw calls)",
                    r.frameStats().drawCalls);
        out["presets"].push_back({{"name", run.label},
                                  {"passes", passes},
                                  {"parts", parts},
                                  {"gpu_frame_ms", {{"median", gpuFrame}}},
                                  {"cpu_ms", cpuSummary},
                                  {"draw_calls", r.frameStats().drawCalls},
                                  {"stats", stats}});
    }
    const auto& startup = out["startup_ms"];
    std::printf("\nstart-up: context %.1f ms, renderer and shaders %.1f ms, park and textures "
                "%.1f ms, first frame %.1f ms\n",
                startup["context"].get<double>(), startup["shaders"].get<double>(),
                startup["park"].get<double>(), startup.value("first_frame", 0.0));
    if (!o.benchJson.empty()) {
        ensureParentDirectory(o.benchJson);
        std::ofstream f(o.benchJson);
        f << out.dump(2) << "\n";
        if (!f) {
            throw UsageError("cannot write '" + o.benchJson + "'");
        }
        std::printf("wrote %s\n", o.benchJson.c_str());
    }
    return kExitOk;
}

} // namespace pfx::cli
