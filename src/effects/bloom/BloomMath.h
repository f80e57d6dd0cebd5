#pragma once
/// CPU side of the bloom: the soft-knee bright pass (bright.frag computes the same
/// curve), the Karis weight of the first downsample, the size of each level of the
/// downsampled chain, and the share of each level in the bloom for a scatter.
/// The GL test compares the bright target with brightPass(); the unit test pins the
/// curve's shape.

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace pfx::bloom {

/// The deepest chain bloom.levels may ask for: at 1920 x 1080 its last level is 7 x 4.
inline constexpr int kMaxLevels = 8;

/// What a pixel of brightness (its largest channel) `brightness` keeps through the
/// bright pass, as a factor of its colour: 0 up to threshold - knee, a quadratic
/// from there to threshold + knee, then (brightness - threshold) / brightness. The
/// quadratic meets both lines with their value and slope, so no edge appears where
/// the threshold is crossed. knee = 0 is the hard threshold.
inline float kneeFactor(float brightness, float threshold, float knee) {
    float kept = brightness - threshold; // above the knee: what exceeds the threshold
    if (knee > 0.0f) {
        const float q = std::clamp(brightness - threshold + knee, 0.0f, 2.0f * knee);
        kept = std::max(kept, q * q / (4.0f * knee));
    }
    return std::max(kept, 0.0f) / std::max(brightness, 1e-4f);
}

/// The bright pass of one colour: `color` times kneeFactor of its largest channel.
/// `softKnee` is the knee as a fraction of the threshold (bloom.knee).
inline glm::vec3 brightPass(glm::vec3 color, float threshold, float softKnee) {
    const float brightness = std::max({color.r, color.g, color.b});
    return color * kneeFactor(brightness, threshold, threshold * softKnee);
}

/// Rec. 709 luma, as common/math.glsl's luminance().
inline float luminance(glm::vec3 c) {
    return glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f));
}

/// Karis's weight of a box of the first downsample: 1 / (1 + luma). A lone very bright
/// pixel (a firefly) counts about as much as a pixel of luma 1 would, so it cannot
/// make a flickering blob of the whole chain.
inline float karisWeight(glm::vec3 c) {
    return 1.0f / (1.0f + luminance(c));
}

/// Size of level `level` of the chain for a frame of `frame`: level 0 (the bright
/// pass) is half the frame, each next level half the previous, never under 1 x 1.
inline glm::ivec2 levelSize(glm::ivec2 frame, int level) {
    glm::ivec2 s = frame;
    for (int i = 0; i <= level; ++i) {
        s = glm::max(s / 2, glm::ivec2(1));
    }
    return s;
}

/// The share of level `level` in the bloom of a chain of `levels` levels: each
/// upsample keeps 1 - scatter of its own level and scatter of the wider ones, so level
/// k has (1 - scatter) scatter^k and the last scatter^(levels - 1); the shares sum to 1.
inline float levelShare(int level, int levels, float scatter) {
    const float wider = std::pow(scatter, static_cast<float>(level));
    return level == levels - 1 ? wider : wider * (1.0f - scatter);
}

} // namespace pfx::bloom
