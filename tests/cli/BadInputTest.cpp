// The bad-input matrix (docs/robustness.md): one row per kind of bad input a user can hand
// parkfx, each run through the real binary. A row states the exact exit code (2: bad usage or
// input, 1: a valid request that could not be carried out, 0: accepted) and the words the
// message must contain: the thing that was wrong (the parameter, the file, the size) and what
// is allowed. No row may end in a crash, a hang (every run has CTest's time limit), an image
// written despite the error, or a silent default.

#include "../support/Process.h"
#include "core/Image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Row {
    const char* name;              ///< the test's name
    std::vector<std::string> args; ///< "{dir}" stands for the row's directory
    int exitCode;
    std::vector<std::string> mentions; ///< each must appear in the output ("{dir}" as above)
    std::string emulate = {};          ///< PARKFX_GL_EMULATE for this run, if any
};

std::ostream& operator<<(std::ostream& os, const Row& row) {
    return os << row.name;
}

void writeFile(const fs::path& path, const std::string& bytes) {
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A grey, square PNG of `side` pixels with `channels` channels (a valid input).
void writePng(const fs::path& path, int side, int channels, std::uint8_t value) {
    fs::create_directories(path.parent_path());
    pfx::Image img(side, side, channels);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        img.pixels[i] = static_cast<std::uint8_t>(value + (i % 7));
    }
    pfx::savePng(path, img);
}

/// A PNG signature and IHDR that declare a `side` x `side` RGB image (side < 65536), and
/// nothing else.
std::string hugePngHeader(unsigned side = 20000) {
    const auto hi = static_cast<unsigned char>(side >> 8);
    const auto lo = static_cast<unsigned char>(side & 0xff);
    const unsigned char bytes[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', // signature
                                   0,    0,   0,   13,  'I',  'H',  'D',  'R',  // chunk
                                   0,    0,   hi,  lo,  0,    0,    hi,   lo,   // side x side
                                   8,    2,   0,   0,   0,    0,    0,    0,
                                   0}; // 8-bit RGB, crc
    return {reinterpret_cast<const char*>(bytes), sizeof(bytes)};
}

/// The four kinds of bad image file, under `dir/name`; `good` is a valid PNG to cut short.
void writeBadImage(const fs::path& file, const std::string& kind, const fs::path& good) {
    if (kind == "empty") {
        writeFile(file, "");
    } else if (kind == "text") {
        writeFile(file, "this is a text file, not an image\n");
    } else if (kind == "truncated") {
        const std::string bytes = readFile(good);
        writeFile(file, bytes.substr(0, bytes.size() / 2));
    } else if (kind == "huge") {
        writeFile(file, hugePngHeader());
    } else if (kind == "many-pixels") { // within the side limit, over the pixel limit
        writeFile(file, hugePngHeader(16384));
    }
}

/// Every input file the rows name, written into `dir`.
void writeInputs(const fs::path& dir) {
    const fs::path good = dir / "good.png";
    writePng(good, 32, 4, 100);
    writeBadImage(dir / "image-many-pixels.png", "many-pixels", good);
    for (const std::string kind : {"empty", "text", "truncated", "huge"}) {
        writeBadImage(dir / ("image-" + kind + ".png"), kind, good);
        // Tonal art maps: six good tones but the third.
        for (int t = 1; t <= 6; ++t) {
            writePng(dir / ("tones-" + kind) / ("tone" + std::to_string(t) + ".png"), 64, 1,
                     static_cast<std::uint8_t>(250 - 30 * t));
        }
        writeBadImage(dir / ("tones-" + kind) / "tone3.png", kind, good);
        // Relief maps: a good colour map, a bad relief map.
        writePng(dir / ("maps-" + kind) / "color.png", 32, 3, 120);
        writeBadImage(dir / ("maps-" + kind) / "relief.png", kind, good);
    }
    for (int t = 1; t <= 6; ++t) {
        if (t != 3) {
            writePng(dir / "tones-missing" / ("tone" + std::to_string(t) + ".png"), 64, 1, 200);
        }
    }
    writePng(dir / "maps-missing" / "color.png", 32, 3, 120);

    // Preset files.
    writeFile(dir / "preset-empty.json", "");
    writeFile(dir / "preset-malformed.json", "{name: \"x\"}\n");
    writeFile(dir / "preset-truncated.json", "{\"name\": \"x\", \"params\": {\"camera.fov\": 4");
    writeFile(dir / "preset-array.json", "[{\"name\": \"x\"}]\n");
    writeFile(dir / "preset-deep.json", std::string(100000, '[') + std::string(100000, ']'));
    writeFile(dir / "preset-huge.json",
              "{\"name\": \"x\", \"note\": \"" + std::string(2 << 20, 'x') + "\"}\n");
    writeFile(dir / "preset-unknown-key.json", "{\"name\": \"x\", \"bogus\": 1}\n");
    writeFile(dir / "preset-unknown-param.json",
              "{\"name\": \"x\", \"params\": {\"nosuch.param\": 1}}\n");
    writeFile(dir / "preset-wrong-type.json",
              "{\"name\": \"x\", \"params\": {\"camera.fov\": \"wide\"}}\n");
    writeFile(dir / "preset-binary.json", std::string("\x00\xff\xfe{\x01", 5));
    writeFile(dir / "preset-overflow.json",
              "{\"name\": \"x\", \"params\": {\"camera.fov\": 1e999}}\n");

    // An output on a full disk: Linux's /dev/full takes the open and fails every write.
    std::error_code ec;
    fs::create_symlink("/dev/full", dir / "full.png", ec);

    // OBJ files.
    const std::string tetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                              "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    writeFile(dir / "empty.obj", "");
    writeFile(dir / "garbage.obj", std::string("\x7f\x45LF\x02\x01 not an OBJ\x00\xff\n", 20));
    writeFile(dir / "malformed.obj", "v 1 2\nv a b c\nf 1 2 x\n");
    writeFile(dir / "out-of-range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    writeFile(dir / "no-faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    writeFile(dir / "not-finite.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nv 0 0 1\n"
                                      "f 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
    writeFile(dir / "no-normals-or-uvs.obj", tetra);
    writeFile(dir / "degenerate.obj", tetra + "f 1 1 2\nf 1 2 2\nv 2 0 0\nf 1 2 5\n");
    {
        // Just over the triangle limit: refused while counting, before parsing.
        std::ofstream out(dir / "millions.obj", std::ios::binary);
        out << tetra;
        const std::string face = "f 1 2 3\n";
        std::string block;
        for (int i = 0; i < 100000; ++i) {
            block += face;
        }
        for (int i = 0; i < 41; ++i) {
            out << block;
        }
    }
    writeFile(dir / "plain-file", "not a directory\n");

    // Camera path files (parkfx record --camera-path FILE).
    const std::string key0 = R"({"time": 0, "position": [0, 2, 10], "yaw": 0, "pitch": 0})";
    writeFile(dir / "path-backwards.json",
              "[" + key0 + R"(, {"time": 2, "position": [1, 2, 10], "yaw": 0, "pitch": 0},
                              {"time": 1, "position": [2, 2, 10], "yaw": 0, "pitch": 0}])");
    writeFile(dir / "path-overflow.json",
              "[" + key0 + R"(, {"time": 2, "position": [1, 2, 1e999], "yaw": 0, "pitch": 0}])");
    writeFile(dir / "path-too-long.json",
              "[" + key0 + R"(, {"time": 3600, "position": [1, 2, 10], "yaw": 0, "pitch": 0}])");
    writeFile(dir / "preset-position-overflow.json",
              R"({"name": "x", "camera": {"position": [1e300, 2, 3], "yaw": 0, "pitch": 0}})");
    writeFile(dir / "path-float-overflow.json",
              "[" + key0 + R"(, {"time": 2, "position": [1, 2, 10], "yaw": 1e300, "pitch": 0}])");
    fs::create_directories(dir / "empty-shaders");
}

// clang-format off
const std::vector<Row> kRows = {
    // --- the command line ---
    {"UnknownSubcommand", {"frobnicate"}, 2, {"frobnicate"}},
    {"UnknownOption", {"render", "--frobnicate"}, 2, {"--frobnicate"}},
    {"UnknownPreset", {"render", "--preset", "nosuch"}, 2, {"unknown preset 'nosuch'", "park"}},
    {"UnknownParameter", {"render", "--set", "nosuch.param=1"}, 2, {"unknown parameter 'nosuch.param'"}},
    {"SetWithoutValue", {"render", "--set", "camera.fov"}, 2, {"camera.fov", "key=value"}},
    {"NumberThatIsText", {"render", "--set", "camera.fov=abc"}, 2, {"camera.fov", "not a number", "[10, 150]"}},
    {"EmptyNumber", {"render", "--set", "camera.fov="}, 2, {"camera.fov", "not a number"}},
    {"BooleanThatIsText", {"render", "--set", "dof.enabled=maybe"}, 2, {"dof.enabled", "true or false"}},
    {"ChoiceNotListed", {"render", "--set", "dof.precision=bogus"}, 2, {"dof.precision", "'bogus'", "one of"}},
    {"ColourWithTwoComponents", {"render", "--set", "hatching.paper=1,1"}, 2, {"hatching.paper", "three"}},
    {"NumberOutOfRange", {"render", "--set", "camera.fov=1000"}, 2, {"camera.fov", "out of range", "[10, 150]"}},
    {"IntegerOutOfRange", {"render", "--set", "ssao.rays=100000"}, 2, {"ssao.rays", "out of range"}},
    {"NotANumber", {"render", "--set", "camera.fov=nan"}, 2, {"camera.fov", "'nan'"}},
    {"Infinity", {"render", "--set", "camera.fov=inf"}, 2, {"camera.fov", "'inf'", "finite"}},
    {"BadFrameCount", {"render", "--frames", "-3"}, 2, {"--frames"}},
    {"TimeStepNotANumber", {"render", "--time-step", "nan"}, 2, {"--time-step", "finite"}},
    {"BadCamera", {"render", "--camera", "1,2"}, 2, {"--camera"}},
    {"BadDriverEmulation", {"render"}, 2, {"PARKFX_GL_EMULATE", "'bogus'", "no-timer"}, "bogus"},
    // --- sizes ---
    {"SizeZeroByZero", {"render", "--size", "0x0"}, 2, {"--size '0x0'"}},
    {"SizeNegative", {"render", "--size", "-4x3"}, 2, {"--size '-4x3'"}},
    {"SizeNotWxH", {"render", "--size", "abc"}, 2, {"--size 'abc'"}},
    {"SizeOneByOneRenders", {"render", "--size", "1x1"}, 0, {"{dir}/out.png"}},
    {"Size16385", {"render", "--size", "16385x16385"}, 2, {"--size '16385x16385'", "too large", "16384"}},
    {"SizeBeyondTheGpusLimit", {"render", "--size", "640x480"}, 2, {"640x480", "exceeds this GPU's limit of 512x512"}, "max-size=512"},
    {"SizeBeyondTheGpusMemory", {"render", "--size", "4096x4096"}, 2, {"4096x4096", "MiB of render targets", "32 MiB"}, "memory=64"},
    {"BenchSizeBeyondTheGpusLimit", {"bench", "--size", "64x48,640x480", "--frames", "1"}, 2, {"640x480", "512x512"}, "max-size=512"},
    // --- preset files ---
    {"PresetMissing", {"render", "--preset", "{dir}/no-such.json"}, 2, {"{dir}/no-such.json"}},
    {"PresetEmpty", {"render", "--preset", "{dir}/preset-empty.json"}, 2, {"{dir}/preset-empty.json", "empty"}},
    {"PresetMalformed", {"render", "--preset", "{dir}/preset-malformed.json"}, 2, {"{dir}/preset-malformed.json", "JSON"}},
    {"PresetTruncated", {"render", "--preset", "{dir}/preset-truncated.json"}, 2, {"{dir}/preset-truncated.json", "JSON"}},
    {"PresetBinary", {"render", "--preset", "{dir}/preset-binary.json"}, 2, {"{dir}/preset-binary.json", "JSON"}},
    {"PresetArray", {"render", "--preset", "{dir}/preset-array.json"}, 2, {"{dir}/preset-array.json", "object"}},
    {"PresetDeeplyNested", {"render", "--preset", "{dir}/preset-deep.json"}, 2, {"{dir}/preset-deep.json", "object"}},
    {"PresetHuge", {"render", "--preset", "{dir}/preset-huge.json"}, 2, {"{dir}/preset-huge.json", "larger than 1 MiB"}},
    {"PresetUnknownKey", {"render", "--preset", "{dir}/preset-unknown-key.json"}, 2, {"{dir}/preset-unknown-key.json", "'bogus'"}},
    {"PresetUnknownParameter", {"render", "--preset", "{dir}/preset-unknown-param.json"}, 2, {"{dir}/preset-unknown-param.json", "'nosuch.param'"}},
    {"PresetNumberOverflow", {"render", "--preset", "{dir}/preset-overflow.json"}, 2, {"{dir}/preset-overflow.json", "out of range", "1e999"}},
    {"PresetCameraBeyondAFloat", {"render", "--preset", "{dir}/preset-position-overflow.json"}, 2, {"{dir}/preset-position-overflow.json", "camera.position[0]", "finite number"}},
    {"PresetWrongValueType", {"render", "--preset", "{dir}/preset-wrong-type.json"}, 2, {"{dir}/preset-wrong-type.json", "camera.fov", "not a number"}},
    // --- the paint image ---
    {"PaintImageMissing", {"render", "--preset", "paint", "--set", "paint.image={dir}/no-such.png"}, 2, {"paint.image", "{dir}/no-such.png", "does not exist"}},
    {"PaintImageEmpty", {"render", "--preset", "paint", "--set", "paint.image={dir}/image-empty.png"}, 2, {"{dir}/image-empty.png", "is empty"}},
    {"PaintImageNotAnImage", {"render", "--preset", "paint", "--set", "paint.image={dir}/image-text.png"}, 2, {"{dir}/image-text.png", "not a readable image"}},
    {"PaintImageTruncated", {"render", "--preset", "paint", "--set", "paint.image={dir}/image-truncated.png"}, 2, {"{dir}/image-truncated.png", "truncated"}},
    {"PaintImageHuge", {"render", "--preset", "paint", "--set", "paint.image={dir}/image-huge.png"}, 2, {"{dir}/image-huge.png", "20000x20000", "16384x16384"}},
    {"PaintImageTooManyPixels", {"render", "--preset", "paint", "--set", "paint.image={dir}/image-many-pixels.png"}, 2, {"{dir}/image-many-pixels.png", "16384x16384", "268435456 pixels", "8192x8192"}},
    // --- relief maps ---
    {"ReliefMapsMissingDirectory", {"render", "--preset", "relief", "--set", "relief.maps={dir}/no-such"}, 2, {"relief.maps", "{dir}/no-such", "does not exist"}},
    {"ReliefMapMissing", {"render", "--preset", "relief", "--set", "relief.maps={dir}/maps-missing"}, 2, {"{dir}/maps-missing/relief.png", "does not exist"}},
    {"ReliefMapEmpty", {"render", "--preset", "relief", "--set", "relief.maps={dir}/maps-empty"}, 2, {"{dir}/maps-empty/relief.png", "is empty"}},
    {"ReliefMapNotAnImage", {"render", "--preset", "relief", "--set", "relief.maps={dir}/maps-text"}, 2, {"{dir}/maps-text/relief.png", "not a readable image"}},
    {"ReliefMapTruncated", {"render", "--preset", "relief", "--set", "relief.maps={dir}/maps-truncated"}, 2, {"{dir}/maps-truncated/relief.png", "truncated"}},
    {"ReliefMapHuge", {"render", "--preset", "relief", "--set", "relief.maps={dir}/maps-huge"}, 2, {"{dir}/maps-huge/relief.png", "20000x20000"}},
    // --- hatching tones ---
    {"TonesMissingDirectory", {"render", "--preset", "hatching", "--set", "hatching.tones={dir}/no-such"}, 2, {"hatching.tones", "{dir}/no-such", "does not exist"}},
    {"ToneMissing", {"render", "--preset", "hatching", "--set", "hatching.tones={dir}/tones-missing"}, 2, {"{dir}/tones-missing/tone3.png"}},
    {"ToneEmpty", {"render", "--preset", "hatching", "--set", "hatching.tones={dir}/tones-empty"}, 2, {"{dir}/tones-empty/tone3.png", "is empty"}},
    {"ToneNotAnImage", {"render", "--preset", "hatching", "--set", "hatching.tones={dir}/tones-text"}, 2, {"{dir}/tones-text/tone3.png", "not a readable image"}},
    {"ToneTruncated", {"render", "--preset", "hatching", "--set", "hatching.tones={dir}/tones-truncated"}, 2, {"{dir}/tones-truncated/tone3.png", "truncated"}},
    {"ToneHuge", {"render", "--preset", "hatching", "--set", "hatching.tones={dir}/tones-huge"}, 2, {"{dir}/tones-huge/tone3.png", "20000x20000"}},
    // --- OBJ models (the glass object) ---
    {"ObjMissing", {"render", "--preset", "glass", "--set", "glass.model={dir}/no-such.obj"}, 2, {"glass.model", "{dir}/no-such.obj", "does not exist"}},
    {"ObjEmpty", {"render", "--preset", "glass", "--set", "glass.model={dir}/empty.obj"}, 2, {"{dir}/empty.obj", "empty"}},
    {"ObjGarbage", {"render", "--preset", "glass", "--set", "glass.model={dir}/garbage.obj"}, 2, {"{dir}/garbage.obj", "no triangles"}},
    {"ObjMalformed", {"render", "--preset", "glass", "--set", "glass.model={dir}/malformed.obj"}, 2, {"{dir}/malformed.obj", "cannot be parsed", "line 3"}},
    {"ObjIndexOutOfRange", {"render", "--preset", "glass", "--set", "glass.model={dir}/out-of-range.obj"}, 2, {"{dir}/out-of-range.obj"}},
    {"ObjWithoutFaces", {"render", "--preset", "glass", "--set", "glass.model={dir}/no-faces.obj"}, 2, {"{dir}/no-faces.obj", "no triangles"}},
    {"ObjNotFinite", {"render", "--preset", "glass", "--set", "glass.model={dir}/not-finite.obj"}, 2, {"{dir}/not-finite.obj", "vertex 3", "not a finite number"}},
    // --- a file typed for a technique that is off (the park preset has none on) ---
    {"PaintImageMissingWhileOff", {"render", "--preset", "park", "--set", "paint.image={dir}/no-such.png"}, 2, {"paint.image", "{dir}/no-such.png", "does not exist"}},
    {"PaintImageNotAnImageWhileOff", {"render", "--preset", "park", "--set", "paint.image={dir}/image-text.png"}, 2, {"paint.image", "{dir}/image-text.png", "not a readable image"}},
    {"ReliefMapsMissingWhileOff", {"render", "--preset", "park", "--set", "relief.maps={dir}/no-such"}, 2, {"relief.maps", "{dir}/no-such", "does not exist"}},
    {"TonesMissingWhileOff", {"view", "--preset", "park", "--set", "hatching.tones={dir}/no-such"}, 2, {"hatching.tones", "{dir}/no-such", "does not exist"}},
    {"ObjMissingWhileOff", {"render", "--preset", "park", "--set", "glass.model={dir}/no-such.obj"}, 2, {"glass.model", "{dir}/no-such.obj", "does not exist"}},
    {"ObjGarbageWhileOff", {"render", "--preset", "park", "--set", "glass.model={dir}/garbage.obj"}, 2, {"glass.model", "{dir}/garbage.obj", "no triangles"}},
    {"ObjWithoutNormalsOrUvsRenders", {"render", "--preset", "glass", "--set", "glass.model={dir}/no-normals-or-uvs.obj"}, 0, {"{dir}/out.png"}},
    {"ObjWithDegenerateTrianglesRenders", {"render", "--preset", "glass", "--set", "glass.model={dir}/degenerate.obj"}, 0, {"{dir}/out.png"}},
    {"ObjWithMillionsOfTriangles", {"render", "--preset", "glass", "--set", "glass.model={dir}/millions.obj"}, 2, {"{dir}/millions.obj", "more than 4000000 triangles"}},
    // --- shaders ---
    {"ShaderDirectoryMissing", {"render", "--shaders", "{dir}/no-such"}, 2, {"{dir}/no-such", "does not exist"}},
    {"ShaderDirectoryIsAFile", {"render", "--shaders", "{dir}/plain-file"}, 2, {"{dir}/plain-file", "not a directory"}},
    {"ShaderDirectoryWithoutShaders", {"render", "--shaders", "{dir}/empty-shaders"}, 1, {"{dir}/empty-shaders", "not found"}},
    // --- output ---
    {"OutputUnderProc", {"render", "-o", "/proc/parkfx/x.png"}, 2, {"/proc/parkfx"}},
    {"OutputUnderAFile", {"render", "-o", "{dir}/plain-file/x.png"}, 2, {"{dir}/plain-file"}},
    {"OutputIsADirectory", {"render", "-o", "{dir}"}, 2, {"'{dir}'", "is a directory"}},
    {"OutputNotPng", {"render", "-o", "{dir}/out.jpg"}, 2, {"{dir}/out.jpg", "PNG images only", ".png"}},
    {"OutputOnAFullDisk", {"render", "--size", "64x48", "-o", "{dir}/full.png"}, 1, {"{dir}/full.png", "failed", "No space left on device", "no file was left"}},
    {"ViewUiScaleOutOfRange", {"view", "--ui-scale", "9"}, 2, {"--ui-scale", "9", "not in range"}},
    {"ViewUiScaleNotANumber", {"view", "--ui-scale", "nan"}, 2, {"--ui-scale", "0.5 to 4"}},
    {"ScreenshotNotPng", {"view", "--screenshot", "{dir}/shot.bmp"}, 2, {"--screenshot file", "{dir}/shot.bmp", ".png"}},
    {"BenchJsonUnderAFile", {"bench", "--size", "64x48", "--frames", "1", "--json", "{dir}/plain-file/b.json"}, 2, {"{dir}/plain-file", "Not a directory"}},
    {"BenchCompareMissing", {"bench", "--compare", "{dir}/a.json", "{dir}/b.json"}, 2, {"{dir}/a.json"}},
    // --- record ---
    {"RecordSecondsZero", {"record", "--seconds", "0", "-o", "{dir}/out.webp"}, 2, {"--seconds", "more than 0"}},
    {"RecordSecondsNegative", {"record", "--seconds", "-1", "-o", "{dir}/out.webp"}, 2, {"--seconds", "-1", "0 to 600"}},
    {"RecordSecondsText", {"record", "--seconds", "long", "-o", "{dir}/out.webp"}, 2, {"--seconds", "long"}},
    {"RecordFpsZero", {"record", "--fps", "0", "-o", "{dir}/out.webp"}, 2, {"--fps", "1 to 60"}},
    {"RecordFpsTooMany", {"record", "--fps", "240", "-o", "{dir}/out.webp"}, 2, {"--fps", "1 to 60"}},
    {"RecordFpsFraction", {"record", "--fps", "2.5", "-o", "{dir}/out.webp"}, 2, {"--fps", "2.5"}},
    {"RecordFormatUnknown", {"record", "-o", "{dir}/out.avi"}, 2, {"{dir}/out.avi", ".webp", ".gif", ".mp4"}},
    {"RecordMp4OddSize", {"record", "--size", "65x48", "-o", "{dir}/out.mp4"}, 2, {"{dir}/out.mp4", "even width and height", "65x48"}},
    {"RecordCameraPathUnknown", {"record", "--camera-path", "spiral", "-o", "{dir}/out.webp"}, 2, {"'spiral'", "still, orbit"}},
    {"RecordCameraPathFileMissing", {"record", "--camera-path", "{dir}/no-such.json", "-o", "{dir}/out.webp"}, 2, {"{dir}/no-such.json", "does not exist"}},
    {"RecordCameraPathBackwards", {"record", "--camera-path", "{dir}/path-backwards.json", "-o", "{dir}/out.webp"}, 2, {"{dir}/path-backwards.json", "key 3", "times must increase"}},
    {"RecordCameraPathNumberOverflow", {"record", "--camera-path", "{dir}/path-overflow.json", "-o", "{dir}/out.webp"}, 2, {"{dir}/path-overflow.json", "finite"}},
    {"RecordCameraPathBeyondAFloat", {"record", "--camera-path", "{dir}/path-float-overflow.json", "-o", "{dir}/out.webp"}, 2, {"{dir}/path-float-overflow.json", "key 2.yaw", "finite number"}},
    {"RecordCameraPathTooLong", {"record", "--camera-path", "{dir}/path-too-long.json", "-o", "{dir}/out.webp"}, 2, {"{dir}/path-too-long.json", "key 2", "600 s"}},
    {"RecordGifTooLong", {"record", "--preset", "showcase", "-o", "{dir}/out.gif"}, 2, {".gif", "1050 frames of 640x360", "512 MiB", ".webp"}},
    {"RecordOrbitCentreNotThreeNumbers", {"record", "--camera-path", "orbit:1,2", "-o", "{dir}/out.webp"}, 2, {"orbit:x,y,z", "'1,2'", "three finite numbers"}},
    {"RecordTourOfAPresetWithoutOne", {"record", "--preset", "park", "--camera-path", "tour", "-o", "{dir}/out.webp"}, 2, {"'park' has no tour"}},
    {"RecordAnimateNotANumber", {"record", "--animate", "dof.enabled=0:1", "-o", "{dir}/out.webp"}, 2, {"dof.enabled", "only numbers"}},
    {"RecordAnimateOutOfRange", {"record", "--animate", "dof.s=0:9", "-o", "{dir}/out.webp"}, 2, {"dof.s", "out of range", "[0, 0.2]"}},
    {"RecordAnimateOneValue", {"record", "--animate", "dof.s=0.01", "-o", "{dir}/out.webp"}, 2, {"dof.s", "at least two values"}},
    {"RecordAnimateUnknownKey", {"record", "--animate", "dof.focal=1:2", "-o", "{dir}/out.webp"}, 2, {"unknown parameter 'dof.focal'"}},
    {"RecordAnimateSomethingRebuilt", {"record", "--animate", "paint.noise_octaves=1:4", "-o", "{dir}/out.webp"}, 2, {"paint.noise_octaves", "--set instead"}},
};
// clang-format on

std::string expand(std::string text, const std::string& dir) {
    for (auto at = text.find("{dir}"); at != std::string::npos; at = text.find("{dir}")) {
        text.replace(at, 5, dir);
    }
    return text;
}

class BadInput : public ::testing::TestWithParam<Row> {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("parkfx-bad-" + std::string(GetParam().name) + "-" + std::to_string(getpid()));
        fs::remove_all(dir);
        writeInputs(dir);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    fs::path dir;
};

TEST_P(BadInput, ExitsWithItsCodeAndNamesTheProblem) {
    const Row& row = GetParam();
    const std::string d = dir.string();
    std::vector<std::string> argv = {"/usr/bin/env"};
    if (!row.emulate.empty()) {
        argv.push_back("PARKFX_GL_EMULATE=" + row.emulate);
    }
    argv.push_back(PARKFX_BINARY);
    for (const std::string& a : row.args) {
        argv.push_back(expand(a, d));
    }
    // Renders default to a small size and an output in the row's directory.
    const bool render = row.args.front() == "render";
    const auto has = [&](const std::string& flag) {
        return std::find(row.args.begin(), row.args.end(), flag) != row.args.end();
    };
    if (render && !has("--size")) {
        argv.insert(argv.end(), {"--size", "64x48"});
    }
    if (render && !has("-o")) {
        argv.insert(argv.end(), {"-o", d + "/out.png"});
    }
    const pfx::test::ProcessResult r = pfx::test::runProcess(argv);
    EXPECT_FALSE(r.signaled) << r;
    EXPECT_EQ(r.exitCode, row.exitCode) << r;
    for (const std::string& m : row.mentions) {
        EXPECT_NE(r.output.find(expand(m, d)), std::string::npos)
            << "the output does not mention \"" << expand(m, d) << "\":\n"
            << r;
    }
    if (row.exitCode != 0) {
        for (const auto& entry : fs::directory_iterator(dir)) {
            EXPECT_NE(entry.path().filename().string().rfind("out.", 0), 0u)
                << "a file was written despite the error: " << entry.path();
        }
    }
    if (render && row.exitCode == 0) {
        const pfx::Image out = pfx::loadImage(dir / "out.png", 4, "render output");
        EXPECT_GT(out.width, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Matrix, BadInput, ::testing::ValuesIn(kRows),
                         [](const ::testing::TestParamInfo<Row>& row) {
                             return std::string(row.param.name);
                         });

} // namespace
