#include "effects/shadows/ShadowMath.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace pfx::shadow {

float chebyshev(float m1, float m2, float t, float minVariance) {
    if (t <= m1) {
        return 1.0f;
    }
    const float variance = std::max(m2 - m1 * m1, minVariance);
    const float d = t - m1;
    return variance / (variance + d * d);
}

float reduceBleeding(float p, float amount) {
    if (amount <= 0.0f) {
        return p;
    }
    return std::clamp((p - amount) / (1.0f - amount), 0.0f, 1.0f);
}

std::vector<float> cascadeSplits(float nearPlane, float farPlane, int count, float lambda) {
    std::vector<float> splits;
    cascadeSplits(nearPlane, farPlane, count, lambda, splits);
    return splits;
}

void cascadeSplits(float nearPlane, float farPlane, int count, float lambda,
                   std::vector<float>& splits) {
    splits.clear();
    for (int i = 1; i <= count; ++i) {
        const float f = static_cast<float>(i) / static_cast<float>(count);
        const float logSplit = nearPlane * std::pow(farPlane / nearPlane, f);
        const float uniformSplit = nearPlane + (farPlane - nearPlane) * f;
        splits.push_back(lambda * logSplit + (1.0f - lambda) * uniformSplit);
    }
}

glm::mat4 spotViewProjection(glm::vec3 position, glm::vec3 direction, float coneDegrees,
                             float nearPlane, float farPlane) {
    const glm::vec3 d = glm::normalize(direction);
    const glm::vec3 up = std::abs(d.y) > 0.95f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::mat4 view = glm::lookAt(position, position + d, up);
    const float fov = glm::radians(std::min(2.0f * coneDegrees + 4.0f, 170.0f));
    return glm::perspective(fov, 1.0f, nearPlane, farPlane) * view;
}

Cascade cascadeFor(const glm::mat4& cameraToWorld, float fovY, float aspect, float from, float to,
                   glm::vec3 toSun, int resolution, const Bounds& casters, bool snap) {
    // The slice's eight corners in world space.
    const float ty = std::tan(fovY * 0.5f);
    const float tx = ty * aspect;
    std::array<glm::vec3, 8> corners;
    int k = 0;
    for (float z : {from, to}) {
        for (float sx : {-1.0f, 1.0f}) {
            for (float sy : {-1.0f, 1.0f}) {
                corners[static_cast<std::size_t>(k++)] =
                    glm::vec3(cameraToWorld * glm::vec4(sx * tx * z, sy * ty * z, -z, 1.0f));
            }
        }
    }
    // Its bounding sphere: centred on the axis so the radius depends on the
    // slice only, never on where the camera looks.
    const float zc = std::clamp(0.5f * (from + to) * (1.0f + tx * tx + ty * ty), from, to);
    const glm::vec3 center = glm::vec3(cameraToWorld * glm::vec4(0.0f, 0.0f, -zc, 1.0f));
    float radius = 0.0f;
    for (const glm::vec3& c : corners) {
        radius = std::max(radius, glm::distance(c, center));
    }
    radius = std::ceil(radius * 16.0f) / 16.0f; // a stable size

    const glm::vec3 l = glm::normalize(toSun);
    const glm::vec3 up = std::abs(l.y) > 0.95f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    // A light view whose origin is the world origin: the snap grid stays fixed in space.
    const glm::mat4 lightView = glm::lookAt(glm::vec3(0.0f), -l, up);
    glm::vec3 c = glm::vec3(lightView * glm::vec4(center, 1.0f));
    const float texel = 2.0f * radius / static_cast<float>(resolution);
    if (snap) {
        c.x = std::floor(c.x / texel) * texel;
        c.y = std::floor(c.y / texel) * texel;
    }

    // Depth: from the nearest caster (towards the light) to the slice's far side.
    float casterNear = c.z + radius;
    if (!casters.empty()) {
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 p{(i & 1) ? casters.max.x : casters.min.x,
                              (i & 2) ? casters.max.y : casters.min.y,
                              (i & 4) ? casters.max.z : casters.min.z};
            casterNear = std::max(casterNear, (lightView * glm::vec4(p, 1.0f)).z);
        }
    }
    Cascade out;
    out.view = lightView;
    // In light view space the light looks along -Z: near = -zmax, far = -zmin.
    out.depthNear = -casterNear;
    out.depthFar = -(c.z - radius);
    out.proj = glm::ortho(c.x - radius, c.x + radius, c.y - radius, c.y + radius, out.depthNear,
                          out.depthFar);
    out.viewProj = out.proj * out.view;
    out.texelWorld = texel;
    return out;
}

int cascadeIndex(const std::vector<float>& splits, float z) {
    for (std::size_t i = 0; i < splits.size(); ++i) {
        if (z <= splits[i]) {
            return static_cast<int>(i);
        }
    }
    return static_cast<int>(splits.size()) - 1;
}

} // namespace pfx::shadow
