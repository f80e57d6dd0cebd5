#include "GlTestSupport.h"

#include "render/Embedded.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <utility>

namespace pfx::test {

gl::HeadlessContext& context() {
    static std::unique_ptr<gl::HeadlessContext> ctx =
        gl::HeadlessContext::create(gl::ContextOptions{});
    return *ctx;
}

std::unique_ptr<Renderer> makeRenderer() {
    return makeRenderer(
        std::make_shared<gl::MemoryShaderFiles>(embeddedShaders(), "built-in shaders"));
}

std::unique_ptr<Renderer> makeRenderer(std::shared_ptr<const gl::ShaderFiles> files) {
    auto r = std::make_unique<Renderer>(context(), std::move(files));
    r->params().set("scene.texture_size", "128");
    return r;
}

std::unique_ptr<Renderer>
makeRenderer(const Preset& preset, const std::vector<std::pair<std::string, std::string>>& sets) {
    auto r = makeRenderer();
    r->applyPreset(preset);
    r->params().set("scene.texture_size", "128");
    for (const auto& [key, value] : sets) {
        r->params().set(key, value);
    }
    return r;
}

Image renderImage(Renderer& r, glm::ivec2 size, const CameraPose& camera, int frames, float dt) {
    FrameInput in;
    in.size = size;
    in.camera = camera;
    in.dt = dt;
    for (int i = 0; i < frames; ++i) {
        in.time = static_cast<double>(i) * dt;
        r.render(in);
    }
    return r.readOutput();
}

Image targetImage(Renderer& r, const std::string& name) {
    for (const TargetDesc& desc : r.targets()) {
        if (desc.name == name) {
            return r.viewTarget(desc, 0);
        }
    }
    ADD_FAILURE() << "no target " << name;
    return Image(1, 1, 4);
}

std::unique_ptr<Scene> singleMeshScene(MeshData mesh, const Material& material,
                                       const glm::mat4& model) {
    auto s = std::make_unique<Scene>();
    const int m = s->addMesh("test-mesh", std::move(mesh));
    const int mat = s->addMaterial(material);
    s->add(m, mat, model);
    return s;
}

Material emissive(glm::vec3 color, const std::string& name) {
    Material m;
    m.name = name;
    m.ambient = glm::vec3(0.0f);
    m.diffuse = glm::vec3(0.0f);
    m.specular = glm::vec3(0.0f);
    m.emissive = color;
    return m;
}

Blob findColor(const Image& img, glm::ivec3 color, int tolerance) {
    Blob b;
    glm::dvec2 sum{0.0};
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            if (std::abs(p[0] - color.r) <= tolerance && std::abs(p[1] - color.g) <= tolerance &&
                std::abs(p[2] - color.b) <= tolerance) {
                sum += glm::dvec2(x + 0.5, y + 0.5);
                ++b.pixels;
            }
        }
    }
    if (b.pixels > 0) {
        b.center = glm::vec2(sum / static_cast<double>(b.pixels));
    }
    return b;
}

CameraPose lookAt(glm::vec3 eye, glm::vec3 target) {
    Camera c;
    c.lookAt(eye, target);
    return c.pose();
}

float luma(const Image& img, int x, int y) {
    const std::uint8_t* p = img.at(x, y);
    return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

double differingFraction(const Image& a, const Image& b, int threshold) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        return 1.0;
    }
    std::size_t differing = 0;
    const std::size_t pixels = std::size_t(a.width) * a.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        for (int c = 0; c < a.channels; ++c) {
            const int d =
                std::abs(int(a.pixels[i * a.channels + c]) - int(b.pixels[i * b.channels + c]));
            if (d > threshold) {
                ++differing;
                break;
            }
        }
    }
    return static_cast<double>(differing) / static_cast<double>(pixels);
}

double lumaStdDev(const Image& img) {
    double sum = 0.0;
    double sq = 0.0;
    const double n = static_cast<double>(img.width) * img.height;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const double l = luma(img, x, y);
            sum += l;
            sq += l * l;
        }
    }
    const double mean = sum / n;
    return std::sqrt(std::max(sq / n - mean * mean, 0.0));
}

std::string saveForInspection(const Image& img, const std::string& name) {
    const auto dir = std::filesystem::path("test-output");
    const auto path = dir / (name + ".png");
    savePng(path, img);
    return path.string();
}

void expectMatchesGolden(const Image& img, const std::string& name, double maxMean,
                         double maxFraction) {
    const auto path = std::filesystem::path(PARKFX_GOLDEN_DIR) / (name + ".png");
    const char* update = std::getenv("PARKFX_UPDATE_GOLDEN");
    if (update != nullptr && std::string(update) == "1") {
        savePng(path, img);
        GTEST_SKIP() << "golden image written: " << path.string();
    }
    ASSERT_TRUE(std::filesystem::exists(path))
        << "no golden image " << path.string() << " (run with PARKFX_UPDATE_GOLDEN=1)";
    const Image golden = loadImage(path, 4, "golden image");
    ASSERT_EQ(golden.width, img.width);
    ASSERT_EQ(golden.height, img.height);
    double sum = 0.0;
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        sum += std::abs(int(img.pixels[i]) - int(golden.pixels[i]));
    }
    const double mean = sum / static_cast<double>(img.pixels.size());
    const double fraction = differingFraction(img, golden, 24);
    EXPECT_LE(mean, maxMean) << "differs from " << path.string() << "; see "
                             << saveForInspection(img, "golden-" + name);
    EXPECT_LE(fraction, maxFraction)
        << "differs from " << path.string() << "; see " << saveForInspection(img, "golden-" + name);
}

void GlTest::SetUp() {
    context().debug().checkErrors();
    context().debug().clear();
}

void GlTest::TearDown() {
    context().debug().checkErrors();
    EXPECT_EQ(context().debug().errorCount(), 0) << [] {
        std::string all;
        for (const std::string& m : context().debug().messages()) {
            all += m + "\n";
        }
        return all;
    }();
}

} // namespace pfx::test
