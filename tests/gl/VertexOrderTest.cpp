// The vertex-cache order (render.vertex_cache): switching it re-uploads the
// park's index buffer in the other order (read back: far fewer FIFO cache
// misses with it on), and the image is exactly the same (only how often the
// vertex shader runs changes; VertexCacheTest counts that per mesh).

#include "GlTestSupport.h"

#include "render/GpuScene.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "scene/VertexCache.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{160, 120};

using VertexOrderTest = GlTest;

Image renderWith(const std::string& preset, bool vertexCache) {
    const Preset p = findPreset(preset);
    auto r = makeRenderer(p, {{"render.vertex_cache", vertexCache ? "true" : "false"}});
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

/// The GPU scene's index buffer as uploaded.
std::vector<std::uint32_t> uploadedIndices(Renderer& r) {
    const std::vector<std::byte> bytes = r.gpuScene().indexBuffer().read();
    std::vector<std::uint32_t> out(bytes.size() / sizeof(std::uint32_t));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(std::uint32_t));
    return out;
}

TEST_F(VertexOrderTest, SwitchingReuploadsTheSceneInTheOtherOrder) {
    const Preset p = findPreset("park");
    auto r = makeRenderer();
    r->applyPreset(p);
    r->params().set("scene.texture_size", "128");
    const Image ordered = renderImage(*r, kSize, *p.camera);
    EXPECT_TRUE(r->gpuScene().vertexCache()); // the default
    const std::vector<std::uint32_t> orderedIndices = uploadedIndices(*r);
    r->params().set("render.vertex_cache", "false");
    const Image asBuilt = renderImage(*r, kSize, *p.camera);
    EXPECT_FALSE(r->gpuScene().vertexCache());
    const std::vector<std::uint32_t> builtIndices = uploadedIndices(*r);
    EXPECT_EQ(differingFraction(ordered, asBuilt), 0.0);
    // The same number of indices, in an order that reuses the cache.
    ASSERT_EQ(orderedIndices.size(), builtIndices.size());
    ASSERT_GT(builtIndices.size(), 100000u);
    const double before = fifoMissesPerTriangle(builtIndices, 32);
    const double after = fifoMissesPerTriangle(orderedIndices, 32);
    EXPECT_LT(after, before * 0.8) << "uploaded: " << after << " against " << before;
    r->params().set("render.vertex_cache", "true");
    renderImage(*r, kSize, *p.camera);
    EXPECT_TRUE(r->gpuScene().vertexCache());
}

} // namespace
} // namespace pfx::test
