#pragma once
/// Shared pieces of the GL tests: one headless context per test process, a
/// renderer with the built-in shaders, small test scenes, image helpers, and
/// a fixture that fails any test during which GL reported an error.

#include "core/Image.h"
#include "gl/Context.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pfx::test {

/// The process's headless context (created on first use, debug output on).
gl::HeadlessContext& context();

/// A renderer on the test context with small surface textures (fast to build).
std::unique_ptr<Renderer> makeRenderer();

/// The same with its programs from `files` (a changed copy of the built-in shaders).
std::unique_ptr<Renderer> makeRenderer(std::shared_ptr<const gl::ShaderFiles> files);

/// A renderer with `preset` applied, small surface textures again, then each of `sets`.
std::unique_ptr<Renderer>
makeRenderer(const Preset& preset, const std::vector<std::pair<std::string, std::string>>& sets);

/// Renders `frames` frames of the current settings and returns the output.
Image renderImage(Renderer& r, glm::ivec2 size, const CameraPose& camera, int frames = 1,
                  float dt = 1.0f / 60.0f);

/// The view of the render target `name` (layer 0) after the last frame, as the buffers
/// panel shows it; a failure and a 1 x 1 image when there is no such target.
Image targetImage(Renderer& r, const std::string& name);

/// A scene with one mesh drawn once with one material.
std::unique_ptr<Scene> singleMeshScene(MeshData mesh, const Material& material,
                                       const glm::mat4& model = glm::mat4(1.0f));

/// A material that only emits `color` (unlit: the same from every side).
Material emissive(glm::vec3 color, const std::string& name = "emissive");

/// Centroid (x right, y down, image rows top first) of the pixels within
/// `tolerance` of `color` in every channel, and how many there were.
struct Blob {
    glm::vec2 center{0.0f};
    int pixels = 0;
};
Blob findColor(const Image& img, glm::ivec3 color, int tolerance = 40);

/// Camera pose at `eye` looking at `target`.
CameraPose lookAt(glm::vec3 eye, glm::vec3 target);

/// Rec. 709 luma of a pixel, 0..255.
float luma(const Image& img, int x, int y);
/// Fraction of pixels that differ by more than `threshold` in any channel.
double differingFraction(const Image& a, const Image& b, int threshold = 0);
/// Standard deviation of luma over the image.
double lumaStdDev(const Image& img);

/// Compares `img` with tests/golden/<name>.png: fails when the mean absolute
/// difference exceeds `maxMean` (0..255) or more than `maxFraction` of the pixels
/// differ by more than 24 in a channel. PARKFX_UPDATE_GOLDEN=1 rewrites the file.
void expectMatchesGolden(const Image& img, const std::string& name, double maxMean = 1.5,
                         double maxFraction = 0.01);

/// Writes `img` under the test output directory (for looking at failures); returns the path.
std::string saveForInspection(const Image& img, const std::string& name);

/// Fails the test if GL reported errors while it ran.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
};

} // namespace pfx::test
