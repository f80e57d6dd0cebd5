#pragma once
/// CPU side of the SSAO (task 8): the ray kernel (directions in the unit
/// hemisphere round +Z, from a Poisson-disc or a normal distribution), the
/// dX x dY block grid, and the height-field frame the shader works in.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace pfx::ssao {

enum class Distribution { Poisson, Normal };

/// `count` unit directions with z > 0 (the hemisphere round the normal, +Z),
/// seeded. Poisson: uniform over the hemisphere by dart throwing, keeping the
/// largest minimum angle it can; Normal: the angle from the normal normally
/// distributed (sigma 30 degrees), so the rays gather round the normal.
std::vector<glm::vec3> kernel(int count, Distribution distribution, std::uint32_t seed);

/// The same directions ordered by azimuth, atan2(y, x) from -pi up: the order the
/// height-field march takes them in (each pixel from its own start), so that at each
/// step of its loop neighbouring pixels march nearly the same way.
std::vector<glm::vec3> byAzimuth(std::vector<glm::vec3> directions);

/// Size of the AO target for blocks of dX x dY pixels (each block one texel).
glm::ivec2 blockGridSize(glm::ivec2 frame, glm::ivec2 block);

/// The representative pixel of block `b`: its centre (clamped to the frame).
glm::ivec2 representativePixel(glm::ivec2 b, glm::ivec2 block, glm::ivec2 frame);

/// The block a pixel belongs to.
inline glm::ivec2 blockOf(glm::ivec2 pixel, glm::ivec2 block) {
    return pixel / block;
}

} // namespace pfx::ssao
