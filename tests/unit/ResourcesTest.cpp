// Resources allocated, not numbered by hand: a sampler's unit is its place in
// its program's desc, a uniform's handle its place in the list, a uniform
// block's binding its claim; a name given or claimed twice is an error.

#include "core/Error.h"
#include "gl/Program.h"
#include "render/Effect.h"
#include "render/LitScene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace pfx {
namespace {

/// What a technique's program handles look like (render/Effect.h's convention).
struct DemoProgram {
    gl::ProgramDesc desc{"demo", "common/fullscreen.vert", "demo/demo.frag"};
    gl::TextureUnit first{desc, "uFirst"};
    gl::Uniform<float> scale{desc, "uScale"};
    gl::TextureUnit second{desc, "uSecond"};
    gl::Uniform<glm::vec3> colour{desc, "uColour"};
};

TEST(ResourcesTest, HandlesTakeTheirPlacesInTheDescsLists) {
    const DemoProgram p;
    EXPECT_EQ(p.first.index, 0u);
    EXPECT_EQ(p.second.index, 1u);
    EXPECT_EQ(p.scale.slot, 0);
    EXPECT_EQ(p.colour.slot, 1);
    EXPECT_EQ(p.desc.samplers, (std::vector<std::string>{"uFirst", "uSecond"}));
    EXPECT_EQ(p.desc.uniforms, (std::vector<std::string>{"uScale", "uColour"}));
    EXPECT_EQ(p.desc.unitOf("uSecond").index, 1u);
    EXPECT_THROW(p.desc.unitOf("uThird"), RuntimeError);
}

TEST(ResourcesTest, ANameAddedTwiceToADescIsAnError) {
    gl::ProgramDesc d{"demo", "a.vert", "a.frag"};
    d.addSampler("uTex");
    EXPECT_THROW(d.addSampler("uTex"), RuntimeError);
    d.addUniform("uValue");
    EXPECT_THROW(d.addUniform("uValue"), RuntimeError);
}

TEST(ResourcesTest, ABlockClaimedTwiceIsAnErrorNamingBothClaims) {
    gl::BlockBindings blocks;
    EXPECT_EQ(blocks.claim("Frame", "the renderer"), 0u);
    EXPECT_EQ(blocks.claim("Shadow", "shadows"), 1u);
    try {
        blocks.claim("Shadow", "bloom");
        FAIL() << "a second claim of a block was taken";
    } catch (const RuntimeError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("shadows"), std::string::npos) << what;
        EXPECT_NE(what.find("bloom"), std::string::npos) << what;
    }
    EXPECT_EQ(blocks.at("Shadow"), 1u);
    EXPECT_FALSE(blocks.find("AoLens"));
    try {
        blocks.at("AoLens");
        FAIL() << "an unclaimed block has a binding";
    } catch (const RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("Frame, Shadow"), std::string::npos) << e.what();
    }
}

TEST(ResourcesTest, TwoTechniquesClaimingOneSceneSamplerIsAnError) {
    const auto info = [](std::string name, std::vector<std::string> samplers) {
        EffectInfo e;
        e.name = std::move(name);
        e.shading.push_back({"DEFINE_OF_" + e.name, std::move(samplers), {}});
        return e;
    };
    const std::vector<EffectInfo> fine = {info("a", {"uA"}), info("b", {"uB", "uC"})};
    EXPECT_EQ(LitScene::samplersOf(fine),
              (std::vector<std::string>{"uSurfaces", "uA", "uB", "uC"}));
    try {
        LitScene::samplersOf({info("a", {"uA"}), info("b", {"uB", "uA"})});
        FAIL() << "a sampler claimed twice was taken";
    } catch (const RuntimeError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("'uA'"), std::string::npos) << what;
        EXPECT_NE(what.find(" a "), std::string::npos) << what;
        EXPECT_NE(what.find(" b"), std::string::npos) << what;
    }
    EXPECT_THROW(LitScene::samplersOf({info("a", {"uSurfaces"})}), RuntimeError)
        << "a technique took the renderer's sampler";
}

TEST(ResourcesTest, TheLitScenesSamplersAreEveryShadingOptionsOnce) {
    const std::vector<std::string>& table = LitScene::samplers();
    ASSERT_FALSE(table.empty());
    EXPECT_EQ(table.front(), "uSurfaces");
    EXPECT_EQ(std::set<std::string>(table.begin(), table.end()).size(), table.size());
    for (const EffectInfo& e : effectRegistry()) {
        for (const ShadingOption& option : e.shading) {
            for (const std::string& sampler : option.samplers) {
                EXPECT_NE(std::find(table.begin(), table.end(), sampler), table.end())
                    << e.name << " " << sampler;
            }
        }
    }
    // A program drawn in the lit scene starts with them; its own follow.
    gl::ProgramDesc d = LitScene::programDesc("demo", "a.vert", "a.frag");
    const gl::TextureUnit own(d, "uOwn");
    EXPECT_EQ(own.index, table.size());
    EXPECT_EQ(d.unitOf("uSurfaces").index, LitScene::surfacesUnit().index);
}

} // namespace
} // namespace pfx
