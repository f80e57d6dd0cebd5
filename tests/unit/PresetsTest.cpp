// Presets: every built-in one parses and applies cleanly; malformed, truncated,
// empty and oversized presets are refused with a message naming the source.

#include "render/Presets.h"
#include "core/Error.h"
#include "render/Settings.h"

#include <gtest/gtest.h>

namespace pfx {
namespace {

std::string errorOf(const std::string& text) {
    try {
        parsePreset(text, "preset file 'x.json'");
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

TEST(PresetsTest, BuiltinPresetsApplyCleanly) {
    const auto& presets = builtinPresets();
    ASSERT_FALSE(presets.empty());
    EXPECT_EQ(presets.front().name, "showcase"); // the viewer's default, the gallery's first
    Settings settings;
    for (const Preset& p : presets) {
        EXPECT_FALSE(p.description.empty()) << p.name;
        EXPECT_TRUE(p.camera.has_value()) << p.name << " has no camera bookmark";
        EXPECT_NO_THROW(settings.applyPreset(p)) << p.name;
    }
}

TEST(PresetsTest, ApplyingAPresetResetsEverythingElse) {
    Settings settings;
    settings.params().set("camera.fov", "90");
    settings.applyPreset(findPreset("park"));
    EXPECT_FLOAT_EQ(settings.camera.fov, 60.0f);
    settings.applyPreset(findPreset("dusk"));
    EXPECT_TRUE(settings.light.lamps);
}

TEST(PresetsTest, ParsesCameraFramesAndParams) {
    const Preset p = parsePreset(R"({"name": "t", "description": "d",
        "camera": {"position": [1, 2, 3], "yaw": 10, "pitch": -5}, "frames": 7,
        "params": {"camera.fov": 45}})",
                                 "t");
    EXPECT_EQ(p.name, "t");
    ASSERT_TRUE(p.camera);
    EXPECT_EQ(p.camera->position, glm::vec3(1, 2, 3));
    EXPECT_EQ(p.frames, 7);
    EXPECT_EQ(p.params["camera.fov"], 45);
}

TEST(PresetsTest, RefusesBadPresetsNamingTheSource) {
    for (const char* bad :
         {"", "{", "{\"name\": \"x\"", "[1, 2]", "42", "{}", R"({"name": ""})",
          R"({"name": "x", "colour": 1})", R"({"name": "x", "frames": 0})",
          R"({"name": "x", "frames": 1.5})", R"({"name": "x", "params": []})",
          R"({"name": "x", "camera": {"position": [1, 2]}})",
          R"({"name": "x", "camera": {"position": [1, 2, 3], "yaw": 0}})",
          R"({"name": "x", "camera": {"position": [1,2,3], "yaw": 0, "pitch": 99}})"}) {
        const std::string e = errorOf(bad);
        EXPECT_NE(e.find("x.json"), std::string::npos)
            << "accepted or unnamed: " << bad << " -> " << e;
    }
    EXPECT_NE(errorOf(std::string(2 << 20, ' ')).find("1 MiB"), std::string::npos);
}

TEST(PresetsTest, UnknownPresetListsTheKnownOnes) {
    try {
        findPreset("nope");
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("park"), std::string::npos);
    }
    EXPECT_THROW(findPreset("missing-file.json"), UsageError);
}

TEST(PresetsTest, UnknownParameterInAPresetIsAnError) {
    Settings settings;
    const Preset p =
        parsePreset(R"({"name": "x", "params": {"dof.nothing": 1}})", "preset file 'x.json'");
    try {
        settings.applyPreset(p);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("file 'x.json'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("dof.nothing"), std::string::npos);
    }
}

} // namespace
} // namespace pfx
