// The command line parsed with CLI11 into app::Options: at most one subcommand (none opens
// the viewer); help, version and bad input come back as an Exit to print, never as a throw.

#include "common/CommandLine.h"

#include "core/Error.h"

#include <CLI/CLI.hpp>

#include <cmath>

namespace pfx::app {
namespace {

void addCommon(CLI::App& app, Options& o, std::string& size, std::vector<std::string>& sets,
               const std::string& sizeHelp = "image size WxH, e.g. 800x600") {
    app.add_option("--size", size, sizeHelp);
    app.add_option("--set", sets, "set a parameter: --set key=value (repeatable)")->take_all();
    app.add_option("--shaders", o.shaderDir,
                   "load shaders from this directory instead of the built-in copy");
    app.add_flag("!--no-program-cache", o.programCache,
                 "compile every program at start: neither read nor write parkfx's program "
                 "cache (under the user's cache folder)");
    app.add_flag("!--no-texture-cache", o.textureCache,
                 "make the park's textures and the techniques' maps at start: neither read "
                 "nor write parkfx's texture cache (under the user's cache folder)");
}

} // namespace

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

std::vector<Size2> parseSizeList(const std::string& text, const std::string& what) {
    std::vector<Size2> sizes;
    for (const std::string& item : splitOn(text, ',')) {
        const Size2 s = parseSize(item, what);
        for (const Size2& earlier : sizes) {
            if (earlier.width == s.width && earlier.height == s.height) {
                throw UsageError(what + " '" + text + "' lists " + std::to_string(s.width) + "x" +
                                 std::to_string(s.height) + " twice; give each size once");
            }
        }
        sizes.push_back(s);
    }
    return sizes;
}

std::variant<Options, Exit> parse(const std::vector<std::string>& args) {
    Options o;
    CLI::App app{"parkfx: eight classic shader techniques on one procedural park.\n"
                 "With no subcommand, opens the viewer."};
    app.set_version_flag("--version", "parkfx 0.1");
    app.require_subcommand(0, 1);
    app.fallthrough(false);

    std::string size;
    std::vector<std::string> sets;
    std::string camera;
    int frames = 0;

    CLI::App* view = app.add_subcommand("view", "open the viewer (the default)");
    CLI::App* render = app.add_subcommand("render", "render one preset headless to a PNG");
    CLI::App* gallery = app.add_subcommand("gallery", "render every preset headless, one PNG each");
    CLI::App* list = app.add_subcommand("list", "list presets (and parameters)");
    CLI::App* bench = app.add_subcommand("bench", "measure per-pass GPU and CPU time");
    CLI::App* soak = app.add_subcommand(
        "soak", "many frames with parameters changing and targets resized: fails if GL objects "
                "or memory grow");
    CLI::App* record = app.add_subcommand(
        "record", "record a preset headless as an animated WebP, a GIF or an MP4 (through ffmpeg)");

    // The viewer's options are accepted with and without the `view` word.
    for (CLI::App* a : {&app, view}) {
        a->add_option("--preset", o.preset, "preset name or .json file");
        addCommon(*a, o, size, sets);
        a->add_option("--frames", o.viewFrames, "quit after N frames (for tests)")
            ->check(CLI::Range(1, 1000000));
        a->add_option("--screenshot", o.screenshot, "write the last frame to this PNG on exit");
        a->add_option("--ui-scale", o.uiScale,
                      "scale of the panel's text and spacing (default: the monitor's content "
                      "scale, followed when the window moves)")
            ->check(CLI::Range(0.5f, 4.0f));
        a->add_flag("!--no-gl-debug", o.glDebug,
                    "no GL debug context (a debug context slows some drivers' timings)");
    }

    render->add_option("--preset", o.preset, "preset name or .json file");
    addCommon(*render, o, size, sets);
    render->add_option("--frames", frames, "frames to render with a fixed time step")
        ->check(CLI::Range(1, 100000));
    render->add_option("--time-step", o.timeStep, "seconds per frame")
        ->check(CLI::Range(0.0f, 1.0f));
    render->add_option("--camera", camera, "camera x,y,z,yaw,pitch (metres, degrees)");
    render->add_option("--dump-targets", o.dumpTargets,
                       "write every named render target to this directory");
    render->add_option("-o,--output", o.output, "output PNG file")->required();
    render->add_flag("!--no-gl-debug", o.glDebug, "do not install the GL debug callback");

    addCommon(*gallery, o, size, sets);
    gallery->add_option("-o,--output", o.output, "output directory")->required();

    list->add_flag("--params", o.listParams, "also list every parameter");
    list->add_flag("--json", o.listJson, "print JSON");

    std::string benchPreset;
    bench->add_option("--preset", benchPreset, "one preset (default: every preset)");
    addCommon(*bench, o, size, sets,
              "frame size WxH, or several: WxH,WxH,... (every run at each; default 1920x1080)");
    bench->add_option("--frames", frames, "measured frames per preset")
        ->check(CLI::Range(1, 100000));
    bench->add_option("--warmup", o.warmup, "frames before measuring")->check(CLI::Range(0, 10000));
    bench->add_option("--json", o.benchJson, "write the results as JSON");
    bench->add_option("--sweep", o.sweep,
                      "one run per value: KEY[+KEY]=V1,V2,... e.g. "
                      "ssao.block_x+ssao.block_y=1,2,4,8");
    bench->add_option("--compare", o.compare, "compare two bench JSON files: OLD NEW")->expected(2);
    bench->add_flag("!--no-limits", o.benchLimits,
                    "skip the limit reference (fetch and fill rates, each full-screen pass's "
                    "least time)");

    std::string soakPreset = "all";
    soak->add_option("--preset", soakPreset, "preset name or .json file (default: all)");
    addCommon(*soak, o, size, sets, "base frame size WxH (default 64x48)");
    soak->add_option("--frames", frames, "frames in all (default 10000)")
        ->check(CLI::Range(200, 10000000));
    soak->add_option("--json", o.benchJson, "write the checkpoints as JSON");

    record->add_option("--preset", o.preset, "preset name or .json file");
    addCommon(*record, o, size, sets, "frame size WxH (default 640x360)");
    record
        ->add_option("--seconds", o.recordSeconds,
                     "length of the clip (default: the camera path's, or 4 s)")
        ->check(CLI::Range(0.0, 600.0));
    record->add_option("--fps", o.recordFps, "frames per second (default 25)")
        ->check(CLI::Range(1, 60));
    record->add_option("--camera", camera,
                       "camera x,y,z,yaw,pitch (metres, degrees): the still camera and the "
                       "orbit's start");
    record->add_option("--camera-path", o.cameraPath,
                       "still, orbit (around the point the camera looks at), orbit:x,y,z, tour "
                       "(the preset's), or a .json file of keys (default: the preset's tour, "
                       "else still)");
    record
        ->add_option("--animate", o.animate,
                     "a number moving through values over the clip: KEY=A:B[:C...] "
                     "(repeatable), e.g. dof.focus_distance=4:30")
        ->take_all();
    record->add_option("-o,--output", o.output, "output file: .webp, .gif or .mp4")->required();
    record->add_flag("!--no-gl-debug", o.glDebug, "do not install the GL debug callback");

    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        return Exit{0, app.help(), false};
    } catch (const CLI::CallForAllHelp&) {
        return Exit{0, app.help("", CLI::AppFormatMode::All), false};
    } catch (const CLI::CallForVersion& e) {
        return Exit{0, e.what(), false};
    } catch (const CLI::ParseError& e) {
        std::string msg = e.what();
        CLI::App* failed = &app;
        for (CLI::App* sub : {render, gallery, list, bench, soak, record, view}) {
            if (sub->parsed()) {
                failed = sub;
            }
        }
        return Exit{kExitUsage,
                    "parkfx: " + msg + "\nRun 'parkfx " +
                        (failed == &app ? std::string() : failed->get_name() + " ") +
                        "--help' for usage.",
                    true};
    }

    try {
        if (render->parsed()) {
            o.command = Command::Render;
        } else if (gallery->parsed()) {
            o.command = Command::Gallery;
        } else if (list->parsed()) {
            o.command = Command::List;
        } else if (bench->parsed()) {
            o.command = Command::Bench;
            if (!benchPreset.empty()) {
                o.preset = benchPreset;
                o.benchAllPresets = false;
            }
        } else if (record->parsed()) {
            o.command = Command::Record;
            if (record->count("--seconds") > 0 && !(o.recordSeconds > 0.0)) {
                throw UsageError("--seconds must be more than 0 (at most 600)");
            }
        } else if (soak->parsed()) {
            o.command = Command::Soak;
            o.preset = soakPreset;
        } else {
            o.command = Command::View;
            // The viewer opens at the first impression unless a preset is named.
            if (app.count("--preset") == 0 && view->count("--preset") == 0) {
                o.preset = "showcase";
            }
        }
        // CLI11's range checks let "nan" through (every comparison with it is false).
        if (!std::isfinite(o.timeStep)) {
            throw UsageError("--time-step must be a finite number of seconds in [0, 1]");
        }
        if (o.uiScale != 0.0f && !(o.uiScale >= 0.5f && o.uiScale <= 4.0f)) {
            throw UsageError("--ui-scale must be a number from 0.5 to 4");
        }
        if (!size.empty() && o.command == Command::Bench) {
            o.benchSizes = parseSizeList(size, "--size");
            o.size = o.benchSizes.front();
        } else if (!size.empty()) {
            o.size = parseSize(size, "--size");
        }
        if (!camera.empty()) {
            o.camera = parseCameraPose(camera);
        }
        if (frames > 0) {
            o.frames = frames;
        }
        for (const std::string& s : sets) {
            if (s.find('=') == std::string::npos || s.front() == '=') {
                throw UsageError("--set expects key=value, got '" + s + "'");
            }
        }
        o.sets = sets;
    } catch (const UsageError& e) {
        return Exit{kExitUsage, std::string("parkfx: ") + e.what(), true};
    }
    return o;
}

} // namespace pfx::app
