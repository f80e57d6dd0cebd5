// The vertex-cache order (render.vertex_cache): switching it re-uploads the
// park's index buffer in the other order, and the image is exactly the same
// (only how often the vertex shader runs changes; VertexCacheTest counts that).

#include "GlTestSupport.h"

#include "render/GpuScene.h"
#include "render/Presets.h"
#include "render/Renderer.h"

#include <gtest/gtest.h>

#include <string>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{160, 120};

using VertexOrderTest = GlTest;

Image renderWith(const std::string& preset, bool vertexCache) {
    const Preset p = findPreset(preset);
    auto r = makeRenderer();
    r->applyPreset(p);
    r->params().set("scene.texture_size", "128");
    r->params().set("render.vertex_cache", vertexCache ? "true" : "false");
    const Image img = renderImage(*r, kSize, *p.camera);
    EXPECT_EQ(r->gpuScene().vertexCache(), vertexCache);
    return img;
}

TEST_F(VertexOrderTest, EitherOrderGivesTheSameImage) {
    // Fresh renderers: the animated techniques (paint) move on from frame to frame.
    for (const std::string preset : {"park", "fisheye", "all"}) {
        const Image ordered = renderWith(preset, true);
        const Image asBuilt = renderWith(preset, false);
        EXPECT_EQ(differingFraction(ordered, asBuilt), 0.0)
            << preset << ": " << saveForInspection(ordered, "vertex-order-" + preset);
    }
}

TEST_F(VertexOrderTest, SwitchingReuploadsTheSceneInTheOtherOrder) {
    const Preset p = findPreset("park");
    auto r = makeRenderer();
    r->applyPreset(p);
    r->params().set("scene.texture_size", "128");
    const Image ordered = renderImage(*r, kSize, *p.camera);
    EXPECT_TRUE(r->gpuScene().vertexCache()); // the default
    r->params().set("render.vertex_cache", "false");
    const Image asBuilt = renderImage(*r, kSize, *p.camera);
    EXPECT_FALSE(r->gpuScene().vertexCache());
    EXPECT_EQ(differingFraction(ordered, asBuilt), 0.0);
    r->params().set("render.vertex_cache", "true");
    renderImage(*r, kSize, *p.camera);
    EXPECT_TRUE(r->gpuScene().vertexCache());
}

} // namespace
} // namespace pfx::test
