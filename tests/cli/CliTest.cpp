// The command line as a user meets it: each test runs the real parkfx binary and checks the
// exact exit code (0 ok, 2 bad usage or input, 1 runtime failure) and that the message names
// the problem (the parameter, the file, the allowed range). Bad input must be caught with a
// clear message, not a crash or a vague error; the successful commands must write the files
// they promise (PNGs of the requested size, target dumps, bench JSON, the gallery).

#include "../support/Process.h"
#include "core/Image.h"
#include "render/LimitMath.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <sys/stat.h>

namespace {

namespace fs = std::filesystem;

using RunResult = pfx::test::ProcessResult;

/// Runs parkfx with `args`, stdout and stderr captured together; `emulate`, if given, is
/// its PARKFX_GL_EMULATE.
RunResult runParkfx(const std::vector<std::string>& args, const std::string& emulate = "") {
    std::vector<std::string> all = {"/usr/bin/env"};
    if (!emulate.empty()) {
        all.push_back("PARKFX_GL_EMULATE=" + emulate);
    }
    all.push_back(PARKFX_BINARY);
    all.insert(all.end(), args.begin(), args.end());
    return pfx::test::runProcess(all);
}

::testing::AssertionResult mentions(const RunResult& r, const std::string& text) {
    if (r.output.find(text) != std::string::npos) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "the output does not mention \"" << text << "\":\n"
                                         << r;
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    ASSERT_TRUE(out.good()) << "cannot write " << path;
}

/// Each test gets its own empty directory under the system's temporary directory.
class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("parkfx-cli-" + std::string(info->name()) + "-" + std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }

    std::string path(const std::string& name) const { return (dir / name).string(); }

    /// A render of the park at a small size with `extra` arguments added.
    RunResult render(std::vector<std::string> extra, const std::string& size = "64x48") {
        std::vector<std::string> args = {"render", "--size", size, "-o", path("out.png")};
        args.insert(args.end(), extra.begin(), extra.end());
        return runParkfx(args);
    }

    fs::path dir;
};

// --- bad usage (the rest of the bad-input matrix is BadInputTest.cpp) -------------------

TEST_F(Cli, TypoedParameterGetsADidYouMeanSuggestion) {
    const RunResult r = render({"--set", "camera.fow=60"});
    EXPECT_EQ(r.exitCode, 2) << r;
    EXPECT_TRUE(mentions(r, "did you mean 'camera.fov'"));
}

TEST_F(Cli, ParameterOutOfRangeNamesTheAllowedRange) {
    // The allowed range as the program itself lists it, so the test follows the parameter.
    const RunResult list = runParkfx({"list", "--params", "--json"});
    ASSERT_EQ(list.exitCode, 0) << list;
    const nlohmann::json params = nlohmann::json::parse(list.output)["params"];
    std::string allowed;
    for (const auto& p : params) {
        if (p["key"] == "camera.fov") {
            allowed = p["allowed"].get<std::string>();
        }
    }
    ASSERT_NE(allowed.find('['), std::string::npos) << "camera.fov lists no range: " << allowed;

    const RunResult r = render({"--set", "camera.fov=1000"});
    EXPECT_EQ(r.exitCode, 2) << r;
    EXPECT_TRUE(mentions(r, "camera.fov"));
    EXPECT_TRUE(mentions(r, "out of range"));
    EXPECT_TRUE(mentions(r, allowed));
}

// --- shaders from a directory --------------------------------------------------------------

TEST_F(Cli, BrokenShaderIsARuntimeErrorNamingFileAndLine) {
    const fs::path shaders = dir / "shaders";
    fs::copy(PARKFX_SOURCE_SHADER_DIR, shaders, fs::copy_options::recursive);
    const fs::path phong = shaders / "scene" / "phong.frag";
    std::string text = readFile(phong);
    ASSERT_FALSE(text.empty()) << phong;
    if (text.back() != '\n') {
        text += '\n';
    }
    const auto brokenLine = std::count(text.begin(), text.end(), '\n') + 1;
    writeFile(phong, text + "float parkfxBroken = parkfxUndeclaredIdentifier;\n");

    const RunResult r = render({"--shaders", shaders.string()});
    EXPECT_EQ(r.exitCode, 1) << r;
    EXPECT_TRUE(mentions(r, "scene/phong.frag:" + std::to_string(brokenLine) + ":"));
    EXPECT_TRUE(mentions(r, "parkfxUndeclaredIdentifier"));
}

// --- successful commands -------------------------------------------------------------------

TEST_F(Cli, RenderWritesAPngOfTheRequestedSize) {
    const RunResult r = render({"--preset", "park"}, "80x56");
    ASSERT_EQ(r.exitCode, 0) << r;
    const pfx::Image image = pfx::loadImage(path("out.png"), 4, "render output");
    EXPECT_EQ(image.width, 80);
    EXPECT_EQ(image.height, 56);
}

TEST_F(Cli, RenderDumpsTargets) {
    const std::string targets = path("targets");
    const RunResult r = render({"--dump-targets", targets});
    ASSERT_EQ(r.exitCode, 0) << r;
    ASSERT_TRUE(fs::exists(targets + "/index.json")) << r;
    const nlohmann::json index = nlohmann::json::parse(readFile(targets + "/index.json"));
    EXPECT_TRUE(index.is_array()) << index.dump(2);
    EXPECT_TRUE(fs::exists(targets + "/scene.color.png")) << r;
    const pfx::Image color = pfx::loadImage(targets + "/scene.color.png", 4, "dumped target");
    EXPECT_EQ(color.width, 64);
    EXPECT_EQ(color.height, 48);
}

TEST_F(Cli, ListListsThePresets) {
    const RunResult r = runParkfx({"list"});
    EXPECT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "park"));
}

TEST_F(Cli, ListParamsShowsFovWithItsAllowedRange) {
    const RunResult r = runParkfx({"list", "--params"});
    EXPECT_EQ(r.exitCode, 0) << r;
    // "  camera.fov   = 60   ...\n                 allowed: a number in [10, 150]"
    static const std::regex kFov(
        R"(camera\.fov[^\n]*\n[^\n]*allowed: [^\n]*\[[-0-9.]+, [-0-9.]+\])");
    EXPECT_TRUE(std::regex_search(r.output, kFov)) << "no 'camera.fov ... allowed: [a, b]':\n" << r;
}

TEST_F(Cli, ListParamsJsonIsValidJson) {
    const RunResult r = runParkfx({"list", "--params", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r;
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.output)) << r;
    ASSERT_TRUE(j.contains("params") && j["params"].is_array()) << r;
    ASSERT_TRUE(j.contains("presets") && j["presets"].is_array()) << r;
    bool fov = false;
    for (const auto& p : j["params"]) {
        fov = fov || p.value("key", "") == "camera.fov";
    }
    EXPECT_TRUE(fov) << r;
}

TEST_F(Cli, HelpExitsZero) {
    const RunResult r = runParkfx({"--help"});
    EXPECT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "render"));
    EXPECT_TRUE(mentions(r, "--preset"));
}

RunResult bench(const std::string& json) {
    return runParkfx({"bench", "--preset", "park", "--size", "64x48", "--frames", "2", "--warmup",
                      "1", "--json", json});
}

TEST_F(Cli, BenchWritesJsonWithPassTimings) {
    const RunResult r = bench(path("bench.json"));
    ASSERT_EQ(r.exitCode, 0) << r;
    const nlohmann::json j = nlohmann::json::parse(readFile(path("bench.json")));
    ASSERT_TRUE(j.contains("presets") && j["presets"].is_array()) << j.dump(2);
    ASSERT_EQ(j["presets"].size(), 1u) << j.dump(2);
    const nlohmann::json& park = j["presets"][0];
    EXPECT_EQ(park.value("name", ""), "park");
    ASSERT_TRUE(park.contains("passes") && park["passes"].is_array()) << park.dump(2);
    ASSERT_FALSE(park["passes"].empty()) << park.dump(2);
    for (const auto& pass : park["passes"]) {
        EXPECT_TRUE(pass.contains("name")) << pass.dump();
        EXPECT_TRUE(pass["gpu_ms"]["median"].is_number()) << pass.dump();
    }
}

TEST_F(Cli, TheSecondStartLoadsEveryProgramFromTheCacheAndNoProgramCacheWritesNone) {
    // Runs with a cache folder of their own: the first compiles and stores, the second
    // loads all it needs; with --no-program-cache, or a driver without program binaries,
    // nothing is read or written.
    const auto run = [&](const std::string& cache, std::vector<std::string> extra,
                         const std::string& emulate = "") {
        std::vector<std::string> args = {"/usr/bin/env",
                                         "PARKFX_CACHE_DIR=" + path(cache),
                                         "PARKFX_GL_EMULATE=" + emulate,
                                         PARKFX_BINARY,
                                         "bench",
                                         "--preset",
                                         "all",
                                         "--size",
                                         "64x48",
                                         "--frames",
                                         "1",
                                         "--warmup",
                                         "0",
                                         "--no-limits",
                                         "--json",
                                         path("b.json")};
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult r = pfx::test::runProcess(args);
        EXPECT_EQ(r.exitCode, 0) << r;
        return nlohmann::json::parse(readFile(path("b.json"))).value("program_cache", "");
    };
    const std::string first = run("cache", {});
    if (first.find("no program binary format") != std::string::npos) {
        GTEST_SKIP() << first;
    }
    std::smatch m;
    ASSERT_TRUE(std::regex_search(first, m, std::regex("^0 loaded, ([0-9]+) compiled"))) << first;
    const int compiled = std::stoi(m[1]);
    EXPECT_GT(compiled, 20) << first;
    EXPECT_EQ(std::distance(fs::directory_iterator(path("cache") + "/programs"),
                            fs::directory_iterator{}),
              compiled);
    EXPECT_EQ(run("cache", {}).rfind(std::to_string(compiled) + " loaded, 0 compiled", 0), 0u);
    EXPECT_EQ(run("unused", {"--no-program-cache"}), "off (--no-program-cache)");
    EXPECT_EQ(run("unused", {}, "no-program-binary"),
              "off: this driver offers no program binary format");
    EXPECT_FALSE(fs::exists(path("unused") + "/programs"));
}

TEST_F(Cli, TheSecondStartReadsEveryTextureFromTheCacheAndDrawsTheSameImage) {
    // `all` makes every CPU-made texture: the park's surfaces, the tonal art map and the
    // relief maps. The first start makes and stores them, the second reads them all, and
    // its image is the one drawn with --no-texture-cache, which reads and writes nothing.
    const auto run = [&](const std::string& cache, std::vector<std::string> extra,
                         const std::string& png) {
        std::vector<std::string> args = {"/usr/bin/env", "PARKFX_CACHE_DIR=" + path(cache),
                                         PARKFX_BINARY,  "bench",
                                         "--preset",     "all",
                                         "--size",       "64x48",
                                         "--frames",     "1",
                                         "--warmup",     "0",
                                         "--no-limits",  "--json",
                                         path("b.json")};
        args.insert(args.end(), extra.begin(), extra.end());
        RunResult r = pfx::test::runProcess(args);
        EXPECT_EQ(r.exitCode, 0) << r;
        const std::string summary =
            nlohmann::json::parse(readFile(path("b.json"))).value("texture_cache", "");
        args = {"/usr/bin/env", "PARKFX_CACHE_DIR=" + path(cache),
                PARKFX_BINARY,  "render",
                "--preset",     "all",
                "--size",       "96x64",
                "-o",           path(png)};
        args.insert(args.end(), extra.begin(), extra.end());
        r = pfx::test::runProcess(args);
        EXPECT_EQ(r.exitCode, 0) << r;
        return summary;
    };
    const std::string first = run("cache", {}, "first.png");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(first, m, std::regex("^0 loaded, ([0-9]+) made \\(\\1 new\\)")))
        << first;
    const int made = std::stoi(m[1]);
    EXPECT_GE(made, 13) << first; // 9 surfaces, 1 tonal art map, 3 relief sets
    EXPECT_EQ(std::distance(fs::directory_iterator(path("cache") + "/textures"),
                            fs::directory_iterator{}),
              made);
    EXPECT_EQ(run("cache", {}, "cached.png").rfind(std::to_string(made) + " loaded, 0 made", 0),
              0u);
    EXPECT_EQ(run("unused", {"--no-texture-cache"}, "uncached.png"), "off (--no-texture-cache)");
    EXPECT_FALSE(fs::exists(path("unused") + "/textures"));
    EXPECT_TRUE(readFile(path("cached.png")) == readFile(path("uncached.png")))
        << "the image drawn from cached textures differs from the one drawn from made ones";
    EXPECT_TRUE(readFile(path("first.png")) == readFile(path("uncached.png")));
}

TEST_F(Cli, BenchReportsTheReliefWallsCostPerCoveredPixel) {
    const std::string file = path("relief.json");
    const RunResult r = runParkfx({"bench", "--preset", "relief", "--size", "96x64", "--frames",
                                   "3", "--warmup", "1", "--json", file});
    ASSERT_EQ(r.exitCode, 0) << r;
    const nlohmann::json j = nlohmann::json::parse(readFile(file));
    const nlohmann::json& run = j["presets"][0];
    ASSERT_TRUE(run["parts"].is_array()) << run.dump(2);
    bool found = false;
    for (const auto& part : run["parts"]) {
        found = found || part.value("name", "") == "relief";
    }
    EXPECT_TRUE(found) << "no 'relief' part timing: " << run.dump(2);
    const nlohmann::json& stats = run["stats"];
    ASSERT_TRUE(stats.contains("relief.covered_pixels")) << stats.dump(2);
    EXPECT_GT(stats["relief.covered_pixels"].get<double>(), 96.0 * 64.0 * 0.05)
        << "the preset looks at a wall: it should cover a good part of the image";
    EXPECT_LT(stats["relief.covered_pixels"].get<double>(), 96.0 * 64.0);
    ASSERT_TRUE(stats.contains("relief.ns_per_pixel")) << stats.dump(2);
    EXPECT_GT(stats["relief.ns_per_pixel"].get<double>(), 0.0);
}

TEST_F(Cli, BenchCompareOfAFileWithItselfIsRatioOne) {
    const std::string file = path("bench.json");
    const RunResult b = bench(file);
    ASSERT_EQ(b.exitCode, 0) << b;
    const RunResult r = runParkfx({"bench", "--compare", file, file});
    EXPECT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "1.00"));
}

TEST_F(Cli, BenchCompareWithAMissingFileIsAUsageError) {
    const std::string file = path("bench.json");
    writeFile(file, "{\"presets\": []}\n");
    const std::string missing = path("missing.json");
    const RunResult r = runParkfx({"bench", "--compare", missing, file});
    EXPECT_EQ(r.exitCode, 2) << r;
    EXPECT_TRUE(mentions(r, missing));
}

// --- bench at several sizes, with the limit reference ---------------------------------

RunResult benchSizes(const std::string& sizes, const std::string& json,
                     std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"bench", "--preset", "park", "--size", sizes, "--frames",
                                     "2",     "--warmup", "1",    "--json", json};
    args.insert(args.end(), extra.begin(), extra.end());
    return runParkfx(args);
}

bool positiveNumber(const nlohmann::json& j) {
    return j.is_number() && j.get<double>() > 0.0;
}

TEST_F(Cli, BenchAtSeveralSizesWritesOneEntryPerSizeWithTheLimits) {
    const std::string file = path("sizes.json");
    const RunResult r = benchSizes("64x48,96x64", file);
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "park, 64x48"));
    EXPECT_TRUE(mentions(r, "park, 96x64"));
    EXPECT_TRUE(mentions(r, "limit reference 64x48: fetch RGBA8"));
    EXPECT_TRUE(mentions(r, "limit reference 96x64: fetch RGBA8"));
    EXPECT_TRUE(mentions(r, "full-screen pass"));
    const nlohmann::json j = nlohmann::json::parse(readFile(file));
    const nlohmann::json sizes = nlohmann::json::parse("[[64, 48], [96, 64]]");
    EXPECT_EQ(j["sizes"], sizes) << j.dump(2);
    ASSERT_TRUE(j["presets"].is_array() && j["presets"].size() == 2u) << j.dump(2);
    ASSERT_TRUE(j["limits"].is_array() && j["limits"].size() == 2u) << j.dump(2);
    for (std::size_t i = 0; i < 2; ++i) {
        const nlohmann::json& entry = j["presets"][i];
        EXPECT_EQ(entry.value("name", ""), "park");
        EXPECT_EQ(entry["size"], sizes[i]) << entry.dump(2);
        EXPECT_FALSE(entry["passes"].empty()) << entry.dump(2);
        const nlohmann::json& limits = j["limits"][i];
        EXPECT_EQ(limits["size"], sizes[i]) << limits.dump(2);
        for (const pfx::TexelFormat f : pfx::limits::kTexelFormats) {
            const std::string format(pfx::limits::name(f));
            EXPECT_TRUE(positiveNumber(limits["fetch_taps_per_ns"][format]))
                << format << ": " << limits.dump(2);
            // Fill per stored format: a filtered read's target is its stored format's.
            if (pfx::limits::filtered(f)) {
                EXPECT_FALSE(limits["fill_px_per_ns"].contains(format)) << limits.dump(2);
            } else {
                EXPECT_TRUE(positiveNumber(limits["fill_px_per_ns"][format]))
                    << format << ": " << limits.dump(2);
            }
        }
        // Full-screen passes report their work as the renderer's passes fill it in:
        // each that does is set against the reference.
        ASSERT_TRUE(entry["fullscreen"].is_array()) << entry.dump(2);
        for (const nlohmann::json& pass : entry["fullscreen"]) {
            EXPECT_TRUE(pass["name"].is_string()) << pass.dump(2);
            EXPECT_TRUE(pass["taps_per_pixel"].is_number()) << pass.dump(2);
            ASSERT_TRUE(positiveNumber(pass["limit_ms"])) << pass.dump(2);
            ASSERT_TRUE(positiveNumber(pass["measured_ms"])) << pass.dump(2);
            EXPECT_NEAR(pass["ratio"].get<double>(),
                        pass["measured_ms"].get<double>() / pass["limit_ms"].get<double>(), 1e-9);
        }
    }
}

TEST_F(Cli, BenchWithoutLimitsMeasuresNoReference) {
    const std::string file = path("nolimits.json");
    const RunResult r = benchSizes("64x48", file, {"--no-limits"});
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_FALSE(mentions(r, "limit reference"));
    const nlohmann::json j = nlohmann::json::parse(readFile(file));
    EXPECT_FALSE(j.contains("limits")) << j.dump(2);
    ASSERT_EQ(j["presets"].size(), 1u);
    EXPECT_FALSE(j["presets"][0].contains("fullscreen")) << j.dump(2);
}

TEST_F(Cli, BenchSizeListWithAZeroSizeNamesIt) {
    const RunResult r = benchSizes("64x48,0x0", path("x.json"));
    EXPECT_EQ(r.exitCode, 2) << r;
    EXPECT_TRUE(mentions(r, "--size '0x0'"));
    EXPECT_FALSE(fs::exists(path("x.json")));
}

TEST_F(Cli, BenchSizeListWithANonSizeNamesIt) {
    const RunResult r = benchSizes("64x48,abc", path("x.json"));
    EXPECT_EQ(r.exitCode, 2) << r;
    EXPECT_TRUE(mentions(r, "--size 'abc'"));
    EXPECT_TRUE(mentions(r, "WxH"));
}

/// The rows of a --compare table: (preset, size, ratio).
std::vector<std::tuple<std::string, std::string, std::string>> compareRows(const std::string& out) {
    std::vector<std::tuple<std::string, std::string, std::string>> rows;
    std::istringstream lines(out);
    static const std::regex kRow(R"(^(\S+)\s+(\S+)\s+.*\s([0-9.]+)\s*$)");
    bool table = false;
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (line.rfind("preset", 0) == 0) {
            table = true;
        } else if (table && std::regex_match(line, m, kRow)) {
            rows.emplace_back(m[1], m[2], m[3]);
        }
    }
    return rows;
}

TEST_F(Cli, BenchCompareMatchesEntriesByNameAndSize) {
    const std::string file = path("sizes.json");
    const RunResult b = benchSizes("64x48,96x64", file, {"--no-limits"});
    ASSERT_EQ(b.exitCode, 0) << b;
    // Compared with itself every row is 1.00: an entry matched by name alone would
    // be set against the other size's.
    const RunResult r = runParkfx({"bench", "--compare", file, file});
    ASSERT_EQ(r.exitCode, 0) << r;
    const auto rows = compareRows(r.output);
    std::set<std::string> sizes;
    for (const auto& [preset, size, ratio] : rows) {
        EXPECT_EQ(ratio, "1.00") << preset << " " << size << "\n" << r;
        sizes.insert(size);
    }
    EXPECT_EQ(sizes, (std::set<std::string>{"64x48", "96x64"})) << r;
}

TEST_F(Cli, BenchCompareOfJsonThatIsNoBenchFileIsAUsageError) {
    const std::string good = path("good.json");
    writeFile(good, R"({"presets": [{"name": "park", "passes": []}]})");
    // Valid JSON each, but not what bench writes: no error may escape as an internal one.
    for (const char* text :
         {R"([1, 2])", R"({"presets": [1, 2]})", R"({"presets": {"a": 1}})",
          R"({"presets": [{"name": 3, "passes": []}]})", R"({"presets": [{"name": "park"}]})",
          R"({"presets": [{"name": "park", "passes": [{"name": 3}]}]})"}) {
        const std::string bad = path("bad.json");
        writeFile(bad, text);
        const RunResult r = runParkfx({"bench", "--compare", bad, good});
        EXPECT_EQ(r.exitCode, 2) << text << "\n" << r;
        EXPECT_TRUE(mentions(r, "is not parkfx bench JSON")) << text << "\n" << r;
    }
}

TEST_F(Cli, BenchCompareOfFilesWithNothingInCommonIsAUsageError) {
    const std::string file = path("sizes.json");
    const RunResult b = benchSizes("64x48", file, {"--no-limits"});
    ASSERT_EQ(b.exitCode, 0) << b;
    // The same entries at another size: no row could be printed.
    nlohmann::json other = nlohmann::json::parse(readFile(file));
    for (auto& e : other["presets"]) {
        e["size"] = nlohmann::json::parse("[96, 64]");
    }
    const std::string otherFile = path("other.json");
    writeFile(otherFile, other.dump(2));
    const RunResult r = runParkfx({"bench", "--compare", file, otherFile});
    EXPECT_EQ(r.exitCode, 2) << r;
    EXPECT_TRUE(mentions(r, "no preset at the same size")) << r;
    EXPECT_TRUE(mentions(r, "96x64")) << r; // what each file holds
    EXPECT_TRUE(mentions(r, "64x48")) << r;
}

TEST_F(Cli, BenchCompareReadsAnOlderSingleSizeFile) {
    const std::string file = path("sizes.json");
    const RunResult b = benchSizes("64x48,96x64", file, {"--no-limits"});
    ASSERT_EQ(b.exitCode, 0) << b;
    // An older file: one top-level size, entries without their own, no "sizes".
    nlohmann::json old = nlohmann::json::parse(readFile(file));
    old.erase("sizes");
    old["presets"].erase(1);
    old["presets"][0].erase("size");
    ASSERT_EQ(old["size"], nlohmann::json::parse("[64, 48]"));
    const std::string oldFile = path("old.json");
    writeFile(oldFile, old.dump(2));
    const RunResult r = runParkfx({"bench", "--compare", oldFile, file});
    ASSERT_EQ(r.exitCode, 0) << r;
    const auto rows = compareRows(r.output);
    ASSERT_FALSE(rows.empty()) << r;
    for (const auto& [preset, size, ratio] : rows) {
        EXPECT_EQ(size, "64x48") << r; // the 96x64 entry has no counterpart
        EXPECT_EQ(ratio, "1.00") << r;
    }
}

TEST_F(Cli, GalleryWritesOnePngPerPreset) {
    const std::string out = path("gallery");
    const RunResult r = runParkfx({"gallery", "--size", "64x48", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r;
    const pfx::Image park = pfx::loadImage(out + "/park.png", 4, "gallery image");
    EXPECT_EQ(park.width, 64);
    EXPECT_EQ(park.height, 48);
}

// --- a driver without the optional features (PARKFX_GL_EMULATE) ---------------------------

TEST_F(Cli, WithoutDebugOutputOrTimerQueriesTheImageIsTheSameAndANoteSaysWhy) {
    const RunResult plain = render({"--preset", "park"});
    ASSERT_EQ(plain.exitCode, 0) << plain;
    const pfx::Image expected = pfx::loadImage(path("out.png"), 4, "render output");
    fs::remove(path("out.png"));

    const RunResult r =
        runParkfx({"render", "--preset", "park", "--size", "64x48", "-o", path("out.png")},
                  "no-debug,no-timer");
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "note: no GL debug output (KHR_debug)"));
    EXPECT_TRUE(mentions(r, "note: no timer queries"));
    const pfx::Image image = pfx::loadImage(path("out.png"), 4, "render output");
    EXPECT_EQ(image.pixels, expected.pixels) << "the missing features changed the image";
}

TEST_F(Cli, WithoutAnisotropicFilteringTheRenderSaysSo) {
    const RunResult r = runParkfx(
        {"render", "--preset", "park", "--size", "64x48", "-o", path("out.png")}, "no-anisotropy");
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "note: no anisotropic filtering"));
    EXPECT_TRUE(fs::exists(path("out.png")));
}

// The platform seam (gl/Platform.h): where OpenGL ES lacks a feature, the desktop build
// can be made to take the same fallback.
TEST_F(Cli, WithoutPolygonModeTheWireframeViewDrawsFilledTrianglesAndSaysSo) {
    const std::vector<std::string> wire = {
        "render", "--preset", "fisheye", "--size", "64x48", "--set", "render.wireframe=true", "-o"};
    auto args = wire;
    args.push_back(path("wire.png"));
    ASSERT_EQ(runParkfx(args).exitCode, 0);
    args = {"render", "--preset", "fisheye", "--size", "64x48", "-o", path("filled.png")};
    ASSERT_EQ(runParkfx(args).exitCode, 0);
    args = wire;
    args.push_back(path("emulated.png"));
    const RunResult r = runParkfx(args, "no-polygon-mode");
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "note: no polygon mode"));
    const auto load = [&](const char* name) {
        return pfx::loadImage(path(name), 4, "render output").pixels;
    };
    ASSERT_NE(load("wire.png"), load("filled.png")) << "the wireframe view shows nothing";
    EXPECT_EQ(load("emulated.png"), load("filled.png"));
}

/// Mean absolute difference per channel (0..255) of two RGBA images of one size.
double meanDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    EXPECT_EQ(a.size(), b.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        if (i % 4 != 3) {
            sum += std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
        }
    }
    return sum / (0.75 * static_cast<double>(a.size()));
}

TEST_F(Cli, WithoutClipDistancesTheFisheyeCutsBehindTheEyeInTheFragmentShader) {
    // Without the cut, triangles that reach round behind the eye smear across the image
    // (a mean difference of tens of levels); the fragment shader's discard keeps what
    // clipping keeps.
    const auto render = [&](const char* name, const std::string& emulate) {
        const RunResult r = runParkfx(
            {"render", "--preset", "fisheye", "--size", "128x96", "-o", path(name)}, emulate);
        EXPECT_EQ(r.exitCode, 0) << r;
        return std::make_pair(r, pfx::loadImage(path(name), 4, "render output").pixels);
    };
    const auto clipped = render("clipped.png", "");
    const auto cut = render("cut.png", "no-clip-distance");
    EXPECT_TRUE(mentions(cut.first, "note: no clip distances"));
    EXPECT_LT(meanDifference(clipped.second, cut.second), 0.1);
}

TEST_F(Cli, WithoutBaseInstanceEveryRunOfInstancesIsRepointedToTheSameImage) {
    // `all` draws every batch kind (culled runs, levels of detail, the cube map's faces,
    // the shadow cascades): a run drawn from a wrong first instance moves or drops trees.
    const auto render = [&](const char* name, const std::string& emulate) {
        const RunResult r =
            runParkfx({"render", "--preset", "all", "--size", "128x96", "-o", path(name)}, emulate);
        EXPECT_EQ(r.exitCode, 0) << r;
        return std::make_pair(r, readFile(path(name)));
    };
    const auto based = render("based.png", "");
    const auto repointed = render("repointed.png", "no-base-instance");
    EXPECT_FALSE(mentions(based.first, "no base instance")) << "this driver has no base "
                                                               "instance: nothing is compared";
    EXPECT_TRUE(mentions(repointed.first, "note: no base instance"));
    EXPECT_TRUE(based.second == repointed.second)
        << "the runs drawn from a base instance differ from the re-pointed ones";
}

TEST_F(Cli, WithoutFloatFilteringTheVsmMomentsAreSampledNearestAndItSaysSo) {
    const auto render = [&](const char* name, const std::vector<std::string>& sets,
                            const std::string& emulate) {
        std::vector<std::string> args = {"render", "--preset", "shadows-vsm", "--size",
                                         "128x96", "-o",       path(name)};
        for (const std::string& s : sets) {
            args.insert(args.end(), {"--set", s});
        }
        const RunResult r = runParkfx(args, emulate);
        EXPECT_EQ(r.exitCode, 0) << r;
        return std::make_pair(r, pfx::loadImage(path(name), 4, "render output").pixels);
    };
    const auto filtered = render("filtered.png", {}, "");
    const auto nearest = render("nearest.png", {"shadows.vsm_filter=nearest"}, "");
    const auto emulated = render("emulated.png", {}, "no-float-linear");
    EXPECT_TRUE(mentions(emulated.first, "note: no linear filtering of 32-bit float textures"));
    ASSERT_NE(filtered.second, nearest.second) << "the moments' filter changes nothing";
    EXPECT_EQ(emulated.second, nearest.second) << "the fallback is not nearest sampling";
}

TEST_F(Cli, WithoutTextureReadBackTheDumpReadsThroughAFramebufferWithTheSameValues) {
    const auto dump = [&](const std::string& into, const std::string& emulate) {
        return runParkfx({"render", "--preset", "ssao", "--size", "64x48", "--dump-targets",
                          path(into), "-o", path(into + ".png")},
                         emulate);
    };
    ASSERT_EQ(dump("direct", "").exitCode, 0);
    const RunResult r = dump("framebuffer", "no-readback");
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "note: no texture read-back"));
    int compared = 0;
    for (const auto& entry : fs::directory_iterator(path("direct"))) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".pfm" || name.find("depth") != std::string::npos) {
            continue; // depth has no raw copy without glGetTexImage
        }
        EXPECT_EQ(readFile(entry.path()), readFile(fs::path(path("framebuffer")) / name)) << name;
        ++compared;
    }
    EXPECT_GE(compared, 5) << "the colour targets' raw files (G-buffer, AO) were not compared";
}

TEST_F(Cli, MesasNoOpDriverMeasuresCpuTimesButWritesNoBlankImage) {
    // GALLIUM_NOOP=1 makes Mesa take every GL call and draw nothing: the benchmark's CPU
    // times are then parkfx's own (docs/performance.md); a render would be blank.
    const RunResult b = pfx::test::runProcess(
        {"/usr/bin/env", "GALLIUM_NOOP=1", PARKFX_BINARY, "bench", "--preset", "park", "--size",
         "64x48", "--frames", "3", "--warmup", "1", "--json", path("bench.json")});
    ASSERT_EQ(b.exitCode, 0) << b;
    const nlohmann::json j = nlohmann::json::parse(readFile(path("bench.json")));
    if (j["renderer"].get<std::string>().rfind("NOOP", 0) != 0) {
        GTEST_SKIP() << "the GL driver is not Mesa's (" << j["renderer"] << ")";
    }
    EXPECT_TRUE(mentions(b, "no-op driver (GALLIUM_NOOP): nothing is drawn"));
    EXPECT_TRUE(mentions(b, "no limit reference")) << "rates of a driver that draws nothing";
    const nlohmann::json& park = j["presets"][0];
    EXPECT_GT(park["cpu_ms"]["median"].get<double>(), 0.0);
    EXPECT_GT(park["draw_calls"].get<int>(), 0);
    EXPECT_TRUE(park["gpu_frame_ms"]["median"].is_null()) << "zeros are not GPU times";

    const RunResult r =
        pfx::test::runProcess({"/usr/bin/env", "GALLIUM_NOOP=1", PARKFX_BINARY, "render",
                               "--preset", "park", "--size", "64x48", "-o", path("out.png")});
    EXPECT_EQ(r.exitCode, 2) << r;
    EXPECT_TRUE(mentions(r, "no-op driver (GALLIUM_NOOP is set): it draws nothing"));
    EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(Cli, BenchFrameTimeCountsAPassMadeEveryNthFrameAsOftenAsItRuns) {
    // The cube map made every third frame: in the frame's GPU time (the median of each
    // frame's passes added up) it counts on the frames it runs in, not in every frame
    // (the sum of the passes' medians, about the main pass's time only, or, with one
    // frame in two, the cube map's time in full).
    const RunResult r = runParkfx({"bench", "--preset", "glass", "--size", "64x48", "--frames", "6",
                                   "--warmup", "1", "--no-limits", "--set", "glass.update_every=3",
                                   "--json", path("bench.json")});
    ASSERT_EQ(r.exitCode, 0) << r;
    const nlohmann::json j = nlohmann::json::parse(readFile(path("bench.json")));
    const nlohmann::json& glass = j["presets"][0];
    if (glass["passes"].empty()) {
        GTEST_SKIP() << "no timer queries on this driver";
    }
    double sumOfMedians = 0.0;
    double cubeMap = -1.0;
    for (const nlohmann::json& pass : glass["passes"]) {
        EXPECT_EQ(pass["gpu_ms"]["samples"].get<int>(), 6) << pass.dump();
        sumOfMedians += pass["gpu_ms"]["median"].get<double>();
        if (pass["name"] == "glass.cubemap") {
            cubeMap = pass["gpu_ms"]["p95"].get<double>(); // a frame that made it
        }
    }
    ASSERT_GT(cubeMap, 0.0) << glass.dump(2);
    const nlohmann::json& frame = glass["gpu_frame_ms"];
    // Four frames of six without the cube map (which on this rasteriser costs many times
    // the rest): the median frame is one of those, as the sum of the medians leaves the
    // cube map out too; the mean has its two makings in; the p95 frame is one of them.
    const double median = frame["median"].get<double>();
    const double mean = frame["mean"].get<double>();
    const double p95 = frame["p95"].get<double>();
    EXPECT_LT(median, sumOfMedians + 0.5 * cubeMap) << frame.dump();
    EXPECT_LT(median, 0.5 * p95) << frame.dump();
    EXPECT_GT(mean, 1.5 * median) << frame.dump();
    EXPECT_LT(mean, p95) << frame.dump();
    EXPECT_EQ(frame["samples"].get<int>(), 6) << frame.dump();
    EXPECT_TRUE(mentions(r, "(gpu frame, mean)"));
}

TEST_F(Cli, BenchWithoutTimerQueriesReportsCpuTimesAndNoGpuTimes) {
    const RunResult r = runParkfx({"bench", "--preset", "park", "--size", "64x48", "--frames", "2",
                                   "--warmup", "1", "--json", path("bench.json")},
                                  "no-timer");
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "no GPU times"));
    EXPECT_TRUE(mentions(r, "no limit reference"));
    const nlohmann::json j = nlohmann::json::parse(readFile(path("bench.json")));
    ASSERT_EQ(j["notes"].size(), 1u) << j.dump(2);
    EXPECT_FALSE(j.contains("limits")) << j.dump(2);
    const nlohmann::json& park = j["presets"][0];
    EXPECT_TRUE(park["passes"].empty()) << park.dump(2);
    EXPECT_TRUE(park["gpu_frame_ms"]["median"].is_null()) << park.dump(2);
    EXPECT_TRUE(park["cpu_ms"]["median"].is_number()) << park.dump(2);
}

// --- record -----------------------------------------------------------------------------

/// A tool of the encoder's packages (ffprobe, webpmux) by name, run through env's PATH.
RunResult runTool(std::vector<std::string> args) {
    args.insert(args.begin(), "/usr/bin/env");
    return pfx::test::runProcess(args);
}

/// The lines of `text` that start with `prefix`, the prefix taken off.
std::string lineAfter(const std::string& text, const std::string& prefix) {
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.rfind(prefix, 0) == 0) {
            return line.substr(prefix.size());
        }
    }
    return "(no line '" + prefix + "')";
}

TEST_F(Cli, RecordWritesAnAnimatedWebpOfTheAskedFramesAndSize) {
    const RunResult r =
        runParkfx({"record", "--preset", "glass", "--size", "64x48", "--seconds", "1", "--fps", "6",
                   "--camera-path", "orbit", "-o", path("orbit.webp")});
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(mentions(r, "6 frames, 64x48, 6 fps"));
    // libwebp's own tool reads it back.
    const RunResult info = runTool({"webpmux", "-info", path("orbit.webp")});
    ASSERT_EQ(info.exitCode, 0) << info;
    EXPECT_EQ(lineAfter(info.output, "Canvas size: "), "64 x 48") << info;
    EXPECT_EQ(lineAfter(info.output, "Number of frames: "), "6") << info;
    // A file as any other the user makes: 0666 less the umask (not the 0600 of a temp file).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    EXPECT_EQ(static_cast<unsigned>(fs::status(path("orbit.webp")).permissions()),
              static_cast<unsigned>(0666 & ~mask));
    for (const auto& entry : fs::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string(), "orbit.webp") << "left beside it";
    }
}

TEST_F(Cli, RecordWritesAGifAndAnMp4ThatFfprobeReadsBack) {
    for (const std::string name : {"clip.gif", "clip.mp4"}) {
        const RunResult r = runParkfx({"record", "--preset", "paint", "--size", "48x32",
                                       "--seconds", "0.8", "--fps", "5", "-o", path(name)});
        ASSERT_EQ(r.exitCode, 0) << r;
        const RunResult probe = runTool(
            {"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
             "stream=width,height,nb_read_frames", "-of", "csv=p=0", path(name)});
        ASSERT_EQ(probe.exitCode, 0) << probe;
        EXPECT_EQ(probe.output.substr(0, probe.output.find('\n')), "48,32,4") << name << probe;
    }
}

TEST_F(Cli, RecordedFramesFollowTheAnimatedParameter) {
    // The field of view from narrow to wide over the clip: the first and the last frame of
    // the decoded video differ; without --animate they are the same view.
    const auto frames = [&](const std::vector<std::string>& extra) {
        std::vector<std::string> args = {"record", "--preset",  "park",         "--size",
                                         "32x24",  "--seconds", "0.5",          "--fps",
                                         "4",      "-o",        path("fov.gif")};
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult r = runParkfx(args);
        EXPECT_EQ(r.exitCode, 0) << r;
        const RunResult decode =
            runTool({"ffmpeg", "-v", "error", "-y", "-i", path("fov.gif"), "-fps_mode",
                     "passthrough", "-f", "rawvideo", "-pix_fmt", "gray", path("fov.raw")});
        EXPECT_EQ(decode.exitCode, 0) << decode;
        return readFile(path("fov.raw"));
    };
    const auto difference = [](const std::string& raw) {
        const std::size_t frame = 32 * 24;
        double sum = 0.0;
        for (std::size_t i = 0; i < frame; ++i) {
            sum += std::abs(static_cast<unsigned char>(raw[i]) -
                            static_cast<unsigned char>(raw[raw.size() - frame + i]));
        }
        return sum / static_cast<double>(frame);
    };
    const std::string moving = frames({"--animate", "camera.fov=20:120"});
    const std::string still = frames({});
    ASSERT_EQ(moving.size(), 2u * 32 * 24) << "two frames expected";
    ASSERT_EQ(still.size(), moving.size());
    EXPECT_GT(difference(moving), 10.0);
    EXPECT_LT(difference(still), 2.0);
}

TEST_F(Cli, RecordWithoutFfmpegSaysHowToGetIt) {
    fs::create_directories(path("no-tools"));
    const RunResult r =
        pfx::test::runProcess({"/usr/bin/env", "PATH=" + path("no-tools"), PARKFX_BINARY, "record",
                               "--size", "32x24", "-o", path("out.webp")});
    EXPECT_EQ(r.exitCode, 1) << r;
    EXPECT_TRUE(mentions(r, "no ffmpeg on PATH"));
    EXPECT_TRUE(mentions(r, "apt-get install ffmpeg"));
    EXPECT_FALSE(fs::exists(path("out.webp")));
}

TEST_F(Cli, RecordTakesANameWithAColonAndASpace) {
    // ffmpeg would read "a:" as a protocol; parkfx hands it the name as a file.
    const RunResult r = runParkfx({"record", "--preset", "park", "--size", "32x24", "--seconds",
                                   "0.4", "--fps", "5", "-o", path("a:b c.webp")});
    ASSERT_EQ(r.exitCode, 0) << r;
    EXPECT_TRUE(fs::exists(path("a:b c.webp")));
}

/// parkfx record with `script` as the ffmpeg on PATH, writing `output` in the test's
/// directory; its temporary directory is the test's tmp/, to see what is left there.
RunResult recordWithFakeFfmpeg(const fs::path& dir, const std::string& script,
                               const std::string& output) {
    fs::create_directories(dir / "tools");
    fs::create_directories(dir / "tmp");
    writeFile(dir / "tools" / "ffmpeg", script);
    fs::permissions(dir / "tools" / "ffmpeg", fs::perms::owner_all);
    return pfx::test::runProcess(
        {"/usr/bin/env", "PATH=" + (dir / "tools").string() + ":/usr/bin:/bin",
         "TMPDIR=" + (dir / "tmp").string(), PARKFX_BINARY, "record", "--size", "32x24",
         "--seconds", "20", "--fps", "10", "-o", (dir / output).string()});
}

/// Nothing named out.* beside the clip, nothing in the test's tmp/.
void expectNothingLeft(const fs::path& dir) {
    for (const auto& entry : fs::directory_iterator(dir)) {
        EXPECT_NE(entry.path().filename().string().rfind("out.", 0), 0u) << entry.path();
    }
    EXPECT_TRUE(fs::is_empty(dir / "tmp")) << "ffmpeg's message file was left";
}

TEST_F(Cli, RecordInterruptedStopsFfmpegAndLeavesNoFile) {
    // An ffmpeg that, once started, interrupts parkfx (as Ctrl-C would) and reads on.
    const RunResult r =
        recordWithFakeFfmpeg(dir, "#!/bin/sh\nkill -INT $PPID\nexec cat > /dev/null\n", "out.webp");
    EXPECT_EQ(r.exitCode, 1) << r;
    EXPECT_TRUE(mentions(r, "interrupted"));
    expectNothingLeft(dir);
}

TEST_F(Cli, RecordWhenFfmpegFailsLeavesNoFile) {
    // An ffmpeg that refuses at once: parkfx reports its message, exit 1, nothing left.
    const RunResult r = recordWithFakeFfmpeg(
        dir, "#!/bin/sh\necho 'encoder refused the frames' >&2\nexit 1\n", "out.gif");
    EXPECT_EQ(r.exitCode, 1) << r;
    EXPECT_TRUE(mentions(r, "encoder refused the frames"));
    EXPECT_TRUE(mentions(r, path("out.gif")));
    expectNothingLeft(dir);
}

} // namespace
