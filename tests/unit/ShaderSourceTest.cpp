// The shader loader: #version and defines prepended, #include resolved once
// per file with #line markers, errors for missing files and include cycles,
// and compiler logs mapped back to file:line.

#include "gl/ShaderSource.h"
#include "gl/ShaderError.h"
#include "render/Embedded.h"

#include <gtest/gtest.h>

#include <regex>

namespace pfx::gl {
namespace {

MemoryShaderFiles files() {
    return MemoryShaderFiles(
        {{"main.frag", "#include \"common/a.glsl\"\nvoid main() {}\n"},
         {"common/a.glsl", "#include \"common/b.glsl\"\nfloat a;\n"},
         {"common/b.glsl", "float b;\n"},
         {"twice.frag", "#include \"common/b.glsl\"\n#include "
                        "\"common/b.glsl\"\nvoid main() {}\n"},
         {"cycle1.glsl", "#include \"cycle2.glsl\"\n"},
         {"cycle2.glsl", "#include \"cycle1.glsl\"\nfloat c;\n"},
         {"bad-include.frag", "float x;\n#include \"nope.glsl\"\n"},
         {"versioned.frag", "#version 450\nvoid main() {}\n"},
         {"conditional.frag", "#ifdef X\n#include \"common/b.glsl\"\n#endif\n"}},
        "test files");
}

TEST(ShaderSourceTest, PrependsVersionAndDefines) {
    const ExpandedShader s = expandShader(files(), "main.frag", {"SHADOW_VSM", "CASCADES 4"});
    EXPECT_EQ(s.text.rfind("#version 330 core\n#define PLATFORM_CLIP_DISTANCE 1\n"
                           "#define SHADOW_VSM\n#define CASCADES 4\n",
                           0),
              0u)
        << s.text;
}

// The platform seam: GLSL ES 3.00 gets its version, default precisions and, only where
// the context has the extension, clip distances.
TEST(ShaderSourceTest, GlslEsGetsItsHeaderAndClipDistancesOnlyWithTheExtension) {
    const ShaderTarget es{ShaderDialect::GlslEs300, false};
    const ExpandedShader s = expandShader(files(), "main.frag", {"SHADOW_VSM"}, es);
    EXPECT_EQ(s.text.rfind("#version 300 es\nprecision highp float;\n", 0), 0u) << s.text;
    EXPECT_NE(s.text.find("precision highp sampler2DArrayShadow;\n"), std::string::npos);
    EXPECT_EQ(s.text.find("PLATFORM_CLIP_DISTANCE"), std::string::npos);
    EXPECT_LT(s.text.find("precision highp int;"), s.text.find("#define SHADOW_VSM"));
    const ExpandedShader clip =
        expandShader(files(), "main.frag", {}, {ShaderDialect::GlslEs300, true});
    EXPECT_EQ(
        clip.text.rfind("#version 300 es\n#extension GL_EXT_clip_cull_distance : require\n", 0), 0u)
        << clip.text;
    EXPECT_NE(clip.text.find("#define PLATFORM_CLIP_DISTANCE 1\n"), std::string::npos);
}

TEST(ShaderSourceTest, ResolvesIncludesWithLineMarkers) {
    const ExpandedShader s = expandShader(files(), "main.frag", {});
    ASSERT_EQ(s.files, (std::vector<std::string>{"main.frag", "common/a.glsl", "common/b.glsl"}));
    const auto b = s.text.find("float b;");
    const auto a = s.text.find("float a;");
    const auto m = s.text.find("void main()");
    ASSERT_NE(b, std::string::npos);
    EXPECT_LT(b, a);
    EXPECT_LT(a, m);
    // After an include, the line number of the including file resumes.
    EXPECT_NE(s.text.find("#line 2 1\nfloat a;"), std::string::npos) << s.text;
    EXPECT_NE(s.text.find("#line 2 0\nvoid main()"), std::string::npos) << s.text;
    EXPECT_EQ(s.text.find("#include"), std::string::npos);
}

TEST(ShaderSourceTest, EachFileAtMostOnce) {
    const ExpandedShader s = expandShader(files(), "twice.frag", {});
    const auto first = s.text.find("float b;");
    EXPECT_EQ(s.text.find("float b;", first + 1), std::string::npos);
}

TEST(ShaderSourceTest, ErrorsNameTheFile) {
    try {
        expandShader(files(), "bad-include.frag", {});
        FAIL();
    } catch (const ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("bad-include.frag:2"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nope.glsl"), std::string::npos);
    }
    EXPECT_THROW(expandShader(files(), "missing.frag", {}), ShaderError);
    EXPECT_THROW(expandShader(files(), "versioned.frag", {}), ShaderError);
    // #line markers inside a skipped block would be skipped too: refused.
    EXPECT_THROW(expandShader(files(), "conditional.frag", {}), ShaderError);
    // A cycle is cut by the at-most-once rule instead of recursing forever.
    EXPECT_NO_THROW(expandShader(files(), "cycle1.glsl", {}));
}

TEST(ShaderSourceTest, TranslatesMesaAndNvidiaLogs) {
    const std::vector<std::string> names = {"scene/phong.frag", "common/lighting.glsl"};
    EXPECT_EQ(translateLog("1:42(7): error: `x' undeclared", names),
              "common/lighting.glsl:42:7: error: `x' undeclared");
    EXPECT_EQ(translateLog("0(12) : error C1008: undefined variable \"y\"", names),
              "scene/phong.frag:12: error C1008: undefined variable \"y\"");
    EXPECT_EQ(translateLog("ERROR: 1:7: 'z' : undeclared identifier", names),
              "common/lighting.glsl:7: error: 'z' : undeclared identifier");
    EXPECT_EQ(translateLog("plain line", names), "plain line");
}

TEST(ShaderSourceTest, EmbeddedShadersHaveNoVersionLine) {
    const std::regex version(R"((^|\n)\s*#\s*version)");
    ASSERT_FALSE(embeddedShaders().empty());
    for (const auto& [path, text] : embeddedShaders()) {
        EXPECT_FALSE(std::regex_search(text, version)) << path;
    }
    EXPECT_TRUE(embeddedShaders().contains("common/projection.glsl"));
}

} // namespace
} // namespace pfx::gl
