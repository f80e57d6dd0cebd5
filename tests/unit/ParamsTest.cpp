// Declared-once parameters: every way in (text, JSON, reset) goes through one
// parser that rejects unknown keys, wrong types, NaN and out-of-range values
// with a message naming the key and what is allowed.

#include "core/Params.h"
#include "core/Error.h"
#include "render/Settings.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace pfx {
namespace {

struct Demo {
    bool on = true;
    int count = 4;
    float scale = 0.01f;
    int mode = 0;
    glm::vec3 pos{1.0f, 2.0f, 3.0f};
    glm::vec2 px{10.0f, 20.0f};
    glm::vec3 tint{0.5f, 0.5f, 0.5f};
    std::string file = "a.png";

    void describe(ParamBuilder& b) {
        b.flag("on", on, "switch");
        b.integer("count", count, 1, 64, "how many");
        b.number("s", scale, 0.0f, 0.1f, "blur scale", "1/m");
        b.choice("mode", mode, {"brief", "float"}, "encoding");
        b.vec3("pos", pos, -10.0f, 10.0f, "where", "m");
        b.vec2("px", px, 0.0f, 100.0f, "a pixel", "px");
        b.color("tint", tint, "colour");
        b.text("file", file, "image");
    }
};

class ParamsTest : public ::testing::Test {
protected:
    void SetUp() override {
        set.add("demo", [this](ParamBuilder& b) { demo.describe(b); });
    }
    std::string errorOf(const std::string& key, const std::string& value) {
        try {
            set.set(key, value);
        } catch (const UsageError& e) {
            return e.what();
        }
        return "";
    }
    Demo demo;
    ParamSet set;
};

TEST_F(ParamsTest, DeclarationsBecomeKeysWithDefaults) {
    ASSERT_EQ(set.all().size(), 8u);
    EXPECT_EQ(set.require("demo.px").toString(), "10,20");
    const Param& s = set.require("demo.s");
    EXPECT_EQ(s.type, ParamType::Float);
    EXPECT_EQ(s.defaultText, "0.01");
    EXPECT_EQ(s.unit, "1/m");
    EXPECT_EQ(set.require("demo.mode").toString(), "brief");
    EXPECT_EQ(set.require("demo.pos").toString(), "1,2,3");
}

TEST_F(ParamsTest, SetParsesEveryType) {
    set.set("demo.on", "off");
    set.set("demo.count", "17");
    set.set("demo.s", "0.05");
    set.set("demo.mode", "float");
    set.set("demo.pos", "-1, 0.5 ,9");
    set.set("demo.tint", "#ff8000");
    set.set("demo.px", "3.5, 99");
    set.assign("demo.file=b c.png");
    EXPECT_FALSE(demo.on);
    EXPECT_EQ(demo.count, 17);
    EXPECT_FLOAT_EQ(demo.scale, 0.05f);
    EXPECT_EQ(demo.mode, 1);
    EXPECT_EQ(demo.pos, glm::vec3(-1.0f, 0.5f, 9.0f));
    EXPECT_NEAR(demo.tint.g, 128.0f / 255.0f, 1e-6);
    EXPECT_EQ(demo.file, "b c.png");
    EXPECT_EQ(demo.px, glm::vec2(3.5f, 99.0f));
}

TEST_F(ParamsTest, RejectsBadValuesNamingWhatIsAllowed) {
    EXPECT_NE(errorOf("demo.s", "0.5").find("out of range"), std::string::npos);
    EXPECT_NE(errorOf("demo.s", "0.5").find("[0, 0.1]"), std::string::npos);
    EXPECT_NE(errorOf("demo.s", "abc").find("not a number"), std::string::npos);
    EXPECT_NE(errorOf("demo.s", "nan").find("finite"), std::string::npos);
    EXPECT_NE(errorOf("demo.s", "inf").find("finite"), std::string::npos);
    EXPECT_NE(errorOf("demo.s", "").find("demo.s"), std::string::npos);
    EXPECT_NE(errorOf("demo.count", "2.5").find("not an integer"), std::string::npos);
    EXPECT_NE(errorOf("demo.count", "65").find("[1, 64]"), std::string::npos);
    EXPECT_NE(errorOf("demo.on", "maybe").find("true or false"), std::string::npos);
    EXPECT_NE(errorOf("demo.mode", "other").find("brief|float"), std::string::npos);
    EXPECT_NE(errorOf("demo.pos", "1,2").find("three"), std::string::npos);
    EXPECT_NE(errorOf("demo.pos", "1,2,11").find("out of range"), std::string::npos);
    EXPECT_NE(errorOf("demo.px", "1,2,3").find("two"), std::string::npos);
    EXPECT_NE(errorOf("demo.px", "1,101").find("out of range"), std::string::npos);
    EXPECT_NE(errorOf("demo.tint", "#12345").find("demo.tint"), std::string::npos);
    // A rejected value leaves the old one.
    EXPECT_FLOAT_EQ(demo.scale, 0.01f);
    EXPECT_EQ(demo.count, 4);
}

TEST(ParamsFile, AFileValueIsCheckedWhenSetAndABadOneIsNotKept) {
    std::string path = "good.png";
    std::vector<std::string> checked;
    ParamSet set;
    set.add("demo", [&](ParamBuilder& b) {
        b.file("image", path, "an image", [&](const std::string& p) {
            checked.push_back(p);
            if (p != "good.png") {
                throw UsageError("image '" + p + "' does not exist");
            }
        });
    });
    std::string error;
    try {
        set.set("demo.image", "bad.png");
    } catch (const UsageError& e) {
        error = e.what();
    }
    EXPECT_EQ(error, "demo.image: image 'bad.png' does not exist");
    EXPECT_EQ(path, "good.png") << "the bad value was kept";
    set.set("demo.image", ""); // empty: the built-in, nothing to read
    set.set("demo.image", "good.png");
    EXPECT_EQ(checked, (std::vector<std::string>{"bad.png", "good.png"}));
    EXPECT_EQ(path, "good.png");
}

TEST_F(ParamsTest, DecimalLimitsAreInclusive) {
    float v = 0.5f;
    ParamSet local;
    local.add("t", [&](ParamBuilder& b) { b.number("x", v, 0.05f, 0.3f, "a value"); });
    EXPECT_NO_THROW(local.set("t.x", "0.05"));
    EXPECT_NO_THROW(local.set("t.x", "0.3"));
    EXPECT_THROW(local.set("t.x", "0.30001"), UsageError);
    EXPECT_THROW(local.set("t.x", "0.0499"), UsageError);
}

TEST_F(ParamsTest, UnknownKeysSuggestTheNearestName) {
    const std::string e = errorOf("demo.cont", "3");
    EXPECT_NE(e.find("unknown parameter 'demo.cont'"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'demo.count'"), std::string::npos) << e;
    EXPECT_NE(errorOf("demo.cuont", "3").find("did you mean 'demo.count'"), std::string::npos);
    EXPECT_NE(errorOf("nothing.like.it", "1").find("parkfx list --params"), std::string::npos);
    EXPECT_THROW(set.assign("no-equals-sign"), UsageError);
    EXPECT_THROW(set.assign("=1"), UsageError);
}

TEST_F(ParamsTest, JsonRoundTripAndTypeChecks) {
    set.set("demo.count", "9");
    set.set("demo.pos", "4,5,6");
    const nlohmann::json j = set.toJson();
    EXPECT_EQ(j["demo.count"], 9);
    EXPECT_EQ(j["demo.mode"], "brief");
    set.resetAll();
    EXPECT_EQ(demo.count, 4);
    set.apply(j, "test");
    EXPECT_EQ(demo.count, 9);
    EXPECT_EQ(demo.pos, glm::vec3(4, 5, 6));

    EXPECT_THROW(set.apply(nlohmann::json::parse(R"({"demo.count": "9"})"), "t"), UsageError);
    EXPECT_THROW(set.apply(nlohmann::json::parse(R"({"demo.count": 2.5})"), "t"), UsageError);
    EXPECT_THROW(set.apply(nlohmann::json::parse(R"({"demo.on": 1})"), "t"), UsageError);
    EXPECT_THROW(set.apply(nlohmann::json::parse(R"({"demo.pos": [1, 2]})"), "t"), UsageError);
    EXPECT_NO_THROW(set.apply(nlohmann::json::parse(R"({"demo.px": [1, 2]})"), "t"));
    EXPECT_EQ(demo.px, glm::vec2(1.0f, 2.0f));
    EXPECT_THROW(set.apply(nlohmann::json::parse(R"({"demo.pos": [1, "a", 2]})"), "t"), UsageError);
    EXPECT_THROW(set.apply(nlohmann::json::parse(R"({"demo.zzz": 1})"), "t"), UsageError);
    EXPECT_THROW(set.apply(nlohmann::json::parse(R"([1, 2])"), "t"), UsageError);
    try {
        set.apply(nlohmann::json::parse(R"({"demo.s": 7})"), "preset 'x'");
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("preset 'x'"), std::string::npos);
    }
}

TEST_F(ParamsTest, RevisionGrowsOnEveryChange) {
    const auto r0 = set.revision();
    set.set("demo.count", "5");
    EXPECT_GT(set.revision(), r0);
    const auto r1 = set.revision();
    EXPECT_THROW(set.set("demo.count", "500"), UsageError);
    EXPECT_EQ(set.revision(), r1);
}

TEST(ParamBuilderTest, SizeMarksTheChoiceAsAResourceSize) {
    int mapSize = 1;
    int mode = 0;
    std::vector<Param> params;
    ParamBuilder b(params, "demo");
    b.size("map_size", mapSize, {"128", "256", "512"}, "side of the map");
    b.choice("mode", mode, {"brief", "float"}, "encoding");
    ASSERT_EQ(params.size(), 2u);
    // Otherwise a plain choice: the same type, values, range and default.
    const Param& size = params[0];
    EXPECT_TRUE(size.resourceSize);
    EXPECT_EQ(size.type, ParamType::Choice);
    EXPECT_EQ(size.key, "demo.map_size");
    EXPECT_EQ(size.choices, (std::vector<std::string>{"128", "256", "512"}));
    EXPECT_EQ(size.defaultText, "256");
    EXPECT_EQ(size.allowed(), "one of 128|256|512");
    EXPECT_FALSE(params[1].resourceSize);
}

TEST(SettingsTest, ResourceSizesAreWholeNumbersSmallestFirst) {
    Settings settings;
    int sizes = 0;
    for (const Param& p : settings.params().all()) {
        if (!p.resourceSize) {
            continue;
        }
        ++sizes;
        int last = 0;
        for (const std::string& c : p.choices) {
            const int v = std::stoi(c);
            EXPECT_EQ(std::to_string(v), c) << p.key;
            EXPECT_GT(v, last) << p.key << ": sizes go smallest first";
            last = v;
        }
    }
    EXPECT_GT(sizes, 0);
}

TEST(SizeTest, ParsesAndRejects) {
    const Size2 s = parseSize("800x600", "--size");
    EXPECT_EQ(s.width, 800);
    EXPECT_EQ(s.height, 600);
    EXPECT_EQ(parseSize("1X1", "--size").width, 1);
    for (const char* bad : {"0x0", "0x10", "10x0", "100000x100000", "16385x16", "abc", "800",
                            "800x", "x600", "-1x5", "8x6x2", "1.5x2"}) {
        EXPECT_THROW(parseSize(bad, "--size"), UsageError) << bad;
    }
    try {
        parseSize("0x0", "--size");
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("WIDTHxHEIGHT"), std::string::npos);
    }
}

TEST(SettingsTest, EveryParameterHasHelpAValidDefaultAndAUniqueKey) {
    Settings settings;
    std::set<std::string> keys;
    for (const Param& p : settings.params().all()) {
        EXPECT_TRUE(keys.insert(p.key).second) << "duplicate key " << p.key;
        EXPECT_FALSE(p.help.empty()) << p.key;
        EXPECT_NO_THROW(p.set(p.defaultText)) << p.key << " rejects its own default";
    }
    for (const char* group : {"scene", "camera", "light", "render"}) {
        const auto groups = settings.params().groups();
        EXPECT_NE(std::find(groups.begin(), groups.end(), group), groups.end()) << group;
    }
}

} // namespace
} // namespace pfx
