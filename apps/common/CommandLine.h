#pragma once
/// The command line of parkfx (the README's "Command line"), parsed into a plain
/// struct so the parser is unit-tested without running anything. Both front
/// ends (the viewer and the headless subcommands) take their options from it.
///
///   parkfx [view] [--preset NAME (default showcase)] [--size WxH] [--set key=value]...
///   parkfx render --preset NAME [--size WxH] [--set key=value]... [--frames N]
///                 [--camera x,y,z,yaw,pitch] [--dump-targets DIR] -o FILE.png
///   parkfx gallery [--size WxH] -o DIR
///   parkfx list [--params] [--json]
///   parkfx bench [--preset NAME] [--size WxH[,WxH...]] [--frames N] [--warmup N]
///                [--json FILE] [--sweep KEY=V1,V2,...] [--no-limits]
///   parkfx bench --compare OLD.json NEW.json
///   parkfx soak [--preset NAME] [--size WxH] [--frames N] [--json FILE]
///   parkfx record --preset NAME [--seconds S] [--fps F] [--size WxH] [--set key=value]...
///                 [--camera-path still|orbit[:x,y,z]|tour|FILE.json] [--animate KEY=A:B...]
///                 -o FILE.webp|.gif|.mp4

#include "core/Camera.h"
#include "core/Params.h"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace pfx::app {

enum class Command { View, Render, Gallery, List, Bench, Soak, Record };

struct Options {
    Command command = Command::View;
    std::string preset = "park";   ///< the viewer's default is "showcase"
    std::optional<Size2> size;     ///< bench: the first of benchSizes
    std::vector<std::string> sets; ///< key=value, in order
    std::optional<int> frames;
    std::optional<CameraPose> camera;
    float timeStep = 1.0f / 60.0f;
    std::string output;      ///< render: PNG file; gallery: directory
    std::string dumpTargets; ///< render: directory
    std::string shaderDir;   ///< load shaders from here instead of the embedded copy
    bool glDebug = true;
    bool programCache = true; ///< --no-program-cache: compile every program at start
    bool textureCache = true; ///< --no-texture-cache: make every texture at start
    // list
    bool listParams = false;
    bool listJson = false;
    // bench
    bool benchAllPresets = true;
    std::vector<Size2> benchSizes; ///< --size W1xH1,W2xH2,...: every run at each, in order
    bool benchLimits = true;       ///< measure the limit reference at each size (--no-limits: not)
    int warmup = 10;
    std::string benchJson; ///< bench and soak: write the results here
    std::vector<std::string> compare;
    std::string sweep; ///< "key[+key]=v1,v2,...": one run per value (scalar parameters)
    // record
    double recordSeconds = 0.0; ///< 0: the camera path's length, or 4 s
    int recordFps = 25;
    std::string cameraPath;           ///< empty: the preset's tour, or still
    std::vector<std::string> animate; ///< KEY=V1:V2[:V3...]
    // view (testing aids)
    int viewFrames = 0;     ///< quit after this many frames (0 = run until closed)
    float uiScale = 0.0f;   ///< the panel's scale (0 = the monitor's content scale)
    std::string screenshot; ///< write the last frame here on exit
};

/// What to do instead of running: print `text` and exit with `code`.
struct Exit {
    int code = 0;
    std::string text;
    bool error = false; ///< print to stderr
};

/// `s` cut at every `sep` (empty pieces kept: "a,,b" is three).
std::vector<std::string> splitOn(const std::string& s, char sep);

/// "W1xH1,W2xH2,...": each size as parseSize() takes it (the message names a bad
/// one), each at most once; throws UsageError.
std::vector<Size2> parseSizeList(const std::string& text, const std::string& what);

/// Parses argv (without the program name); never throws.
std::variant<Options, Exit> parse(const std::vector<std::string>& args);

} // namespace pfx::app
