#pragma once
/// CPU twin of the dripping-paint step (shaders/paint/step.frag), the
/// assignment's task 5, translated from its HLSL:
///
///     d = noise(texcoord + vec2(8 time, time)).r * 2 - 1;
///     e = noise(texcoord).r;
///     a = 100 dt;  w = 0.4;
///     d < 0:  d = -d;  r = a e ((1 - d) h.w + d h.y) + h.x - w a e
///     else:            r = a e ((1 - d) h.w + d h.z) + h.x - w a e
///
/// h.x: this texel of the previous frame; h.y: the neighbour up-left; h.z:
/// up-right; h.w: directly above ("up" = up on the wall, +y here, so paint
/// runs down). Texels outside the image hold no paint. Results are clamped
/// to [0, 1].
///
/// Grids are stored bottom row first (row 0 = the bottom of the wall), like
/// the GL texture. The noise is sampled as the GPU does with GL_LINEAR and
/// GL_REPEAT: texel centres at (i + 0.5) / size.

#include "core/Image.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pfx::paint {

struct Grid {
    int width = 0;
    int height = 0;
    std::vector<float> values; ///< row 0 = bottom

    Grid() = default;
    Grid(int w, int h) : width(w), height(h), values(std::size_t(w) * std::size_t(h), 0.0f) {}
    float at(int x, int y) const {
        if (x < 0 || y < 0 || x >= width || y >= height) {
            return 0.0f; // no paint outside the image (the texture's border colour)
        }
        return values[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
    float& operator()(int x, int y) {
        return values[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
};

/// Bilinear, repeating lookup of a 1-channel 8-bit image at GL texture coordinate
/// uv, its rows in upload order (row 0 = the texture's row 0, at v near 0).
inline float sampleRepeat(const Image& noise, glm::vec2 uv) {
    const auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    const float x = uv.x * static_cast<float>(noise.width) - 0.5f;
    const float y = uv.y * static_cast<float>(noise.height) - 0.5f;
    const float fx = std::floor(x);
    const float fy = std::floor(y);
    const float tx = x - fx;
    const float ty = y - fy;
    const int x0 = wrap(static_cast<int>(fx), noise.width);
    const int y0 = wrap(static_cast<int>(fy), noise.height);
    const int x1 = wrap(x0 + 1, noise.width);
    const int y1 = wrap(y0 + 1, noise.height);
    const auto v = [&](int px, int py) { return static_cast<float>(noise.at(px, py)[0]) / 255.0f; };
    const float top = v(x0, y0) * (1.0f - tx) + v(x1, y0) * tx;
    const float bottom = v(x0, y1) * (1.0f - tx) + v(x1, y1) * tx;
    return top * (1.0f - ty) + bottom * ty;
}

/// The assignment's constants.
inline constexpr float kRate = 100.0f; ///< a = kRate * dt
inline constexpr float kLoss = 0.4f;   ///< w

/// One texel of the step.
inline float stepTexel(float hx, float hy, float hz, float hw, float dNoise, float eNoise,
                       float dt) {
    float d = dNoise * 2.0f - 1.0f;
    const float e = eNoise;
    const float a = kRate * dt;
    float r = 0.0f;
    if (d < 0.0f) {
        d = -d;
        r = a * e * ((1.0f - d) * hw + d * hy) + hx - kLoss * a * e;
    } else {
        r = a * e * ((1.0f - d) * hw + d * hz) + hx - kLoss * a * e;
    }
    return std::clamp(r, 0.0f, 1.0f);
}

/// One step of the whole grid; `noise` rows in upload order.
inline Grid step(const Grid& in, const Image& noise, float time, float dt) {
    Grid out(in.width, in.height);
    for (int y = 0; y < in.height; ++y) {
        for (int x = 0; x < in.width; ++x) {
            const glm::vec2 tc{(static_cast<float>(x) + 0.5f) / static_cast<float>(in.width),
                               (static_cast<float>(y) + 0.5f) / static_cast<float>(in.height)};
            const float dn = sampleRepeat(noise, tc + glm::vec2(8.0f * time, time));
            const float en = sampleRepeat(noise, tc);
            out(x, y) = stepTexel(in.at(x, y), in.at(x - 1, y + 1), in.at(x + 1, y + 1),
                                  in.at(x, y + 1), dn, en, dt);
        }
    }
    return out;
}

} // namespace pfx::paint
