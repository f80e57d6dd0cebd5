// Base shading: the GPU's Phong image against a CPU twin of the same formula
// (ambient + diffuse + reflect-based specular), ray-cast per pixel onto the
// analytic sphere. The twin is also run with Blinn's half vector to show the
// test tells the two apart.

#include "GlTestSupport.h"

#include "scene/MeshGen.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <optional>

namespace pfx::test {
namespace {

constexpr glm::ivec2 kSize{256, 192};
const glm::vec3 kEye{0.0f, 0.0f, 4.0f};
const glm::vec3 kLight{4.0f, 3.0f, 5.0f};

struct Shading {
    float diffuse = 0.6f;
    float specular = 0.8f;
    float shininess = 20.0f;
};

float srgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

class PhongTest : public GlTest {
protected:
    Image render(const Shading& s) {
        auto r = makeRenderer();
        Material m;
        m.name = "test";
        m.ambient = glm::vec3(0.0f);
        m.diffuse = glm::vec3(s.diffuse);
        m.specular = glm::vec3(s.specular);
        m.shininess = s.shininess;
        r->setCustomScene(singleMeshScene(meshgen::sphere(1.0f, 128, 64), m));
        r->params().set("light.position", "4,3,5");
        r->params().set("light.color", "1,1,1");
        r->params().set("light.intensity", "1");
        r->params().set("light.ambient", "0,0,0");
        r->params().set("camera.fov", "40");
        const CameraPose pose = lookAt(kEye, glm::vec3(0.0f));
        Image img = renderImage(*r, kSize, pose);
        m_view = Camera(pose).view();
        m_proj = r->projection(kSize);
        return img;
    }

    /// The surface point seen through pixel (x, y) (image rows top first), if any.
    std::optional<glm::vec3> hit(int x, int y) const {
        const glm::vec2 ndc{(static_cast<float>(x) + 0.5f) / kSize.x * 2.0f - 1.0f,
                            1.0f - (static_cast<float>(y) + 0.5f) / kSize.y * 2.0f};
        const glm::mat4 inv = glm::inverse(m_proj * m_view);
        glm::vec4 far = inv * glm::vec4(ndc, 1.0f, 1.0f);
        const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - kEye);
        const float b = glm::dot(kEye, dir);
        const float c = glm::dot(kEye, kEye) - 1.0f;
        const float disc = b * b - c;
        if (disc < 0.0f) {
            return std::nullopt;
        }
        return kEye + dir * (-b - std::sqrt(disc));
    }

    /// The CPU twin of phong.frag for a white light, no ambient, at point P.
    static float twin(glm::vec3 P, const Shading& s, bool blinn) {
        const glm::vec3 N = glm::normalize(P);
        const glm::vec3 V = glm::normalize(kEye - P);
        const glm::vec3 L = glm::normalize(kLight - P);
        const float nDotL = glm::dot(N, L);
        if (nDotL <= 0.0f) {
            return 0.0f;
        }
        const float spec =
            blinn ? std::pow(std::max(glm::dot(N, glm::normalize(L + V)), 0.0f), s.shininess)
                  : std::pow(std::max(glm::dot(glm::reflect(-L, N), V), 0.0f), s.shininess);
        return s.diffuse * nDotL + s.specular * spec;
    }

    /// Mean |rendered - twin| over pixels well inside the sphere's silhouette.
    double meanError(const Image& img, const Shading& s, bool blinn) const {
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < kSize.y; ++y) {
            for (int x = 0; x < kSize.x; ++x) {
                const auto p = hit(x, y);
                if (!p || glm::dot(glm::normalize(*p), glm::normalize(kEye - *p)) < 0.3f) {
                    continue;
                }
                const float expected = 255.0f * srgb(twin(*p, s, blinn));
                sum += std::abs(static_cast<double>(img.at(x, y)[1]) - expected);
                ++n;
            }
        }
        return n > 0 ? sum / n : 1e9;
    }

    glm::mat4 m_view{1.0f};
    glm::mat4 m_proj{1.0f};
};

TEST_F(PhongTest, MatchesTheCpuTwinOfReflectBasedPhong) {
    const Shading s;
    const Image img = render(s);
    const double phong = meanError(img, s, false);
    const double blinn = meanError(img, s, true);
    EXPECT_LT(phong, 2.5) << saveForInspection(img, "phong-twin");
    EXPECT_GT(blinn, 2.0 * phong) << "the image looks like Blinn-Phong, not Phong";
}

TEST_F(PhongTest, LightFacingSideIsBrighter) {
    const Image img = render(Shading{0.8f, 0.0f, 20.0f});
    // The light is up and to the right of the camera: compare points on the
    // sphere's horizontal diameter.
    const int y = kSize.y / 2;
    const int cx = kSize.x / 2;
    const float towards = luma(img, cx + 25, y);
    const float away = luma(img, cx - 25, y);
    EXPECT_GT(towards, away + 30.0f) << saveForInspection(img, "phong-sides");
}

TEST_F(PhongTest, HighlightWhereTheCpuReflectionPutsIt) {
    const Shading s{0.0f, 1.0f, 40.0f};
    const Image img = render(s);
    glm::ivec2 brightest{0};
    float best = -1.0f;
    glm::ivec2 predicted{0};
    float bestTwin = -1.0f;
    for (int y = 0; y < kSize.y; ++y) {
        for (int x = 0; x < kSize.x; ++x) {
            if (const auto p = hit(x, y)) {
                if (const float l = luma(img, x, y); l > best) {
                    best = l;
                    brightest = {x, y};
                }
                if (const float t = twin(*p, s, false); t > bestTwin) {
                    bestTwin = t;
                    predicted = {x, y};
                }
            }
        }
    }
    EXPECT_GT(best, 200.0f);
    EXPECT_LE(std::abs(brightest.x - predicted.x), 2) << saveForInspection(img, "phong-highlight");
    EXPECT_LE(std::abs(brightest.y - predicted.y), 2);
}

} // namespace
} // namespace pfx::test
