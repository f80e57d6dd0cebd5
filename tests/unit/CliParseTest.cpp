// The command-line parser (the README's "Command line"): subcommands, flags, the
// values tests and users rely on, and exit code 2 with a message for misuse.

#include "common/CommandLine.h"
#include "core/Error.h"

#include <gtest/gtest.h>

namespace pfx::app {
namespace {

Options ok(const std::vector<std::string>& args) {
    const auto r = parse(args);
    if (const auto* e = std::get_if<Exit>(&r)) {
        ADD_FAILURE() << "parse failed: " << e->text;
        return {};
    }
    return std::get<Options>(r);
}

Exit fails(const std::vector<std::string>& args) {
    const auto r = parse(args);
    if (const auto* e = std::get_if<Exit>(&r)) {
        return *e;
    }
    ADD_FAILURE() << "parse accepted bad arguments";
    return {};
}

TEST(CliParseTest, EveryCommandThatDrawsTakesNoProgramCacheAndNoTextureCache) {
    EXPECT_TRUE(ok({"render", "-o", "x.png"}).programCache);
    EXPECT_TRUE(ok({"render", "-o", "x.png"}).textureCache);
    for (const char* command : {"view", "render", "gallery", "bench", "soak", "record"}) {
        SCOPED_TRACE(command);
        for (const char* flag : {"--no-program-cache", "--no-texture-cache"}) {
            std::vector<std::string> args = {command, flag};
            if (std::string(command) == "render" || std::string(command) == "gallery" ||
                std::string(command) == "record") {
                args.insert(args.end(),
                            {"-o", std::string(command) == "record" ? "x.webp" : "x.png"});
            }
            const bool program = std::string(flag) == "--no-program-cache";
            EXPECT_EQ(ok(args).programCache, !program) << flag;
            EXPECT_EQ(ok(args).textureCache, program) << flag;
        }
    }
    EXPECT_FALSE(ok({"--no-program-cache"}).programCache);
    EXPECT_FALSE(ok({"--no-texture-cache"}).textureCache);
}

TEST(CliParseTest, NoSubcommandIsTheViewer) {
    EXPECT_EQ(ok({}).command, Command::View);
    const Options o = ok({"--preset", "dof", "--set", "camera.fov=50"});
    EXPECT_EQ(o.command, Command::View);
    EXPECT_EQ(o.preset, "dof");
    ASSERT_EQ(o.sets.size(), 1u);
    EXPECT_EQ(ok({"view", "--frames", "5", "--screenshot", "s.png"}).viewFrames, 5);
    // The viewer opens at the showcase unless a preset is named; render's default stays.
    EXPECT_EQ(ok({}).preset, "showcase");
    EXPECT_EQ(ok({"view"}).preset, "showcase");
    EXPECT_EQ(ok({"view", "--preset", "park"}).preset, "park");
    EXPECT_EQ(ok({"render", "-o", "x.png"}).preset, "park");
}

TEST(CliParseTest, RecordTakesItsFlags) {
    const Options o = ok({"record", "--preset", "glass", "--seconds", "2.5", "--fps", "12",
                          "--camera-path", "orbit:1,2,3", "--animate", "dof.s=0:0.01", "--animate",
                          "camera.fov=40:80", "-o", "x.webp"});
    EXPECT_EQ(o.command, Command::Record);
    EXPECT_EQ(o.preset, "glass");
    EXPECT_DOUBLE_EQ(o.recordSeconds, 2.5);
    EXPECT_EQ(o.recordFps, 12);
    EXPECT_EQ(o.cameraPath, "orbit:1,2,3");
    ASSERT_EQ(o.animate.size(), 2u);
    EXPECT_EQ(o.animate[1], "camera.fov=40:80");
    EXPECT_EQ(fails({"record", "--seconds", "0", "-o", "x.webp"}).code, kExitUsage);
    EXPECT_EQ(fails({"record", "--fps", "0", "-o", "x.webp"}).code, kExitUsage);
    EXPECT_EQ(fails({"record"}).code, kExitUsage); // no -o
}

TEST(CliParseTest, RenderTakesTheContractsFlags) {
    const Options o =
        ok({"render", "--preset", "glass", "--size", "256x192", "--set", "a.b=1", "--set", "c.d=2",
            "--frames", "30", "--camera", "1,2,3,90,-10", "--dump-targets", "dump", "-o", "x.png"});
    EXPECT_EQ(o.command, Command::Render);
    EXPECT_EQ(o.preset, "glass");
    ASSERT_TRUE(o.size);
    EXPECT_EQ(o.size->width, 256);
    EXPECT_EQ(o.size->height, 192);
    EXPECT_EQ(o.sets, (std::vector<std::string>{"a.b=1", "c.d=2"}));
    EXPECT_EQ(o.frames, 30);
    ASSERT_TRUE(o.camera);
    EXPECT_EQ(o.camera->position, glm::vec3(1, 2, 3));
    EXPECT_FLOAT_EQ(o.camera->yaw, 90.0f);
    EXPECT_FLOAT_EQ(o.camera->pitch, -10.0f);
    EXPECT_EQ(o.dumpTargets, "dump");
    EXPECT_EQ(o.output, "x.png");
}

TEST(CliParseTest, OtherSubcommands) {
    EXPECT_EQ(ok({"gallery", "-o", "dir"}).command, Command::Gallery);
    const Options l = ok({"list", "--params"});
    EXPECT_EQ(l.command, Command::List);
    EXPECT_TRUE(l.listParams);
    const Options b = ok({"bench", "--preset", "park", "--frames", "50", "--json", "b.json"});
    EXPECT_EQ(b.command, Command::Bench);
    EXPECT_FALSE(b.benchAllPresets);
    EXPECT_EQ(b.frames, 50);
    EXPECT_TRUE(ok({"bench"}).benchAllPresets);
    EXPECT_EQ(ok({"bench", "--compare", "a.json", "b.json"}).compare.size(), 2u);
}

TEST(CliParseTest, MisuseExitsWithTwoAndSaysWhat) {
    EXPECT_EQ(fails({"paint-it-all"}).code, kExitUsage);
    EXPECT_EQ(fails({"render", "--preset", "park"}).code, kExitUsage); // no -o
    EXPECT_NE(fails({"render", "--size", "0x0", "-o", "x.png"}).text.find("--size"),
              std::string::npos);
    EXPECT_NE(fails({"render", "--size", "100000x100000", "-o", "x.png"}).text.find("too large"),
              std::string::npos);
    EXPECT_NE(fails({"render", "--camera", "1,2,3", "-o", "x.png"}).text.find("five"),
              std::string::npos);
    EXPECT_NE(fails({"render", "--camera", "1,2,3,4,95", "-o", "x.png"}).text.find("pitch"),
              std::string::npos);
    EXPECT_NE(fails({"render", "--set", "nokey", "-o", "x.png"}).text.find("key=value"),
              std::string::npos);
    EXPECT_EQ(fails({"render", "--frames", "0", "-o", "x.png"}).code, kExitUsage);
    EXPECT_EQ(fails({"bench", "--compare", "only-one.json"}).code, kExitUsage);
    const Exit e = fails({"render", "--bogus", "-o", "x.png"});
    EXPECT_TRUE(e.error);
    EXPECT_NE(e.text.find("--help"), std::string::npos);
}

TEST(CliParseTest, HelpAndVersionExitZero) {
    const Exit h = fails({"--help"});
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.text.find("render"), std::string::npos);
    EXPECT_EQ(fails({"render", "--help"}).code, 0);
    EXPECT_EQ(fails({"--version"}).code, 0);
}

// The bench's own options: --size takes a comma list of sizes (each checked as
// --size is everywhere, the bad one named), other commands keep one size, and
// --no-limits turns the limit reference off.
std::string failure(const std::vector<std::string>& args) {
    const auto r = parse(args);
    if (const auto* e = std::get_if<Exit>(&r)) {
        EXPECT_EQ(e->code, 2);
        return e->text;
    }
    ADD_FAILURE() << "parse accepted bad arguments";
    return {};
}

TEST(BenchOptionsTest, SizeListKeepsItsOrder) {
    const Options o = ok({"bench", "--size", "800x600,1920x1080,3840x2160"});
    ASSERT_EQ(o.benchSizes.size(), 3u);
    EXPECT_EQ(o.benchSizes[0].width, 800);
    EXPECT_EQ(o.benchSizes[1].height, 1080);
    EXPECT_EQ(o.benchSizes[2].width, 3840);
    ASSERT_TRUE(o.size);
    EXPECT_EQ(o.size->width, 800);
}

TEST(BenchOptionsTest, OneSizeAndNoSize) {
    const Options one = ok({"bench", "--size", "64x48"});
    ASSERT_EQ(one.benchSizes.size(), 1u);
    EXPECT_EQ(one.benchSizes[0].height, 48);
    EXPECT_TRUE(ok({"bench"}).benchSizes.empty()); // the bench's default, 1920x1080
}

TEST(BenchOptionsTest, BadSizeInTheListIsNamed) {
    EXPECT_NE(failure({"bench", "--size", "64x48,0x0"}).find("'0x0'"), std::string::npos);
    EXPECT_NE(failure({"bench", "--size", "64x48,abc"}).find("'abc'"), std::string::npos);
    EXPECT_NE(failure({"bench", "--size", "64x48,"}).find("''"), std::string::npos);
    EXPECT_NE(failure({"bench", "--size", "64x48,100000x2"}).find("too large"), std::string::npos);
    EXPECT_NE(failure({"bench", "--size", "64x48,64x48"}).find("64x48 twice"), std::string::npos);
}

TEST(BenchOptionsTest, OtherCommandsTakeOneSize) {
    EXPECT_NE(failure({"render", "--size", "64x48,96x64", "-o", "x.png"}).find("'64x48,96x64'"),
              std::string::npos);
}

TEST(BenchOptionsTest, NoLimitsTurnsTheReferenceOff) {
    EXPECT_TRUE(ok({"bench"}).benchLimits);
    EXPECT_FALSE(ok({"bench", "--no-limits"}).benchLimits);
}

} // namespace
} // namespace pfx::app
