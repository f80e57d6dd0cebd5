#include "render/BaseSettings.h"

#include <array>

namespace pfx {

void SceneSettings::describe(ParamBuilder& b) {
    b.integer("seed", seed, 0, 1'000'000'000, "park generator seed: same seed, same park");
    b.rebuilds();
    b.integer("trees", trees, 0, 150, "randomly placed trees");
    b.rebuilds();
    b.integer("bushes", bushes, 0, 150, "randomly placed bushes");
    b.rebuilds();
    b.size("texture_size", textureSize, {"128", "256", "512", "1024"},
           "side of the procedural surface textures, in texels");
    b.choice("anisotropy", anisotropy, {"auto", "1", "2", "4", "8", "16"},
             "anisotropic filtering of the surface textures; auto: 8 on a GPU, 1 (off) on a "
             "software rasteriser such as llvmpipe, where it costs five times the frame");
}

float SceneSettings::maxAnisotropy(bool softwareRenderer) const {
    constexpr std::array<float, 6> kLevels = {0.0f, 1.0f, 2.0f, 4.0f, 8.0f, 16.0f};
    if (anisotropy == 0) {
        return softwareRenderer ? 1.0f : 8.0f;
    }
    return kLevels[static_cast<std::size_t>(anisotropy)];
}

int SceneSettings::textureSide() const {
    constexpr std::array<int, 4> kSides = {128, 256, 512, 1024};
    return kSides[static_cast<std::size_t>(textureSize)];
}

void CameraSettings::describe(ParamBuilder& b) {
    b.number("fov", fov, 10.0f, 150.0f, "vertical field of view of the perspective camera", "deg");
    b.number("near", nearPlane, 0.01f, 10.0f, "near clipping distance", "m");
    b.number("far", farPlane, 20.0f, 5000.0f, "far clipping distance (the fisheye's depth range)",
             "m");
}

void LightSettings::describe(ParamBuilder& b) {
    b.vec3("position", position, -500.0f, 500.0f, "the base point light's position", "m");
    b.color("color", color, "the base point light's colour");
    b.number("intensity", intensity, 0.0f, 10.0f, "the base point light's intensity");
    b.color("ambient", ambient, "ambient light");
    b.flag("sun", sun, "the sun (directional light) is on");
    b.vec3("sun_direction", sunDirection, -1.0f, 1.0f, "direction towards the sun (normalised)");
    b.color("sun_color", sunColor, "the sun's colour");
    b.flag("spot", spot, "the spot lamp by the north avenue is on");
    b.color("spot_color", spotColor, "the spot lamp's colour");
    b.number("spot_intensity", spotIntensity, 0.0f, 20.0f, "the spot lamp's intensity");
    b.number("spot_angle", spotAngle, 5.0f, 80.0f, "the spot cone's half-angle", "deg");
    b.number("spot_softness", spotSoftness, 0.0f, 30.0f, "angle over which the cone's edge fades",
             "deg");
    b.number("spot_range", spotRange, 1.0f, 200.0f, "distance at which the spot light ends", "m");
    b.flag("lamps", lamps, "the lamp posts' point lights are on (dusk)");
    b.color("lamp_color", lampColor, "colour of the lamp posts' lights");
    b.number("lamp_intensity", lampIntensity, 0.0f, 10.0f, "intensity of the lamp posts' lights");
    b.number("lamp_range", lampRange, 1.0f, 100.0f, "distance at which a lamp's light ends", "m");
    b.choice("sky", sky, {"day", "dusk"}, "sky colours");
}

void RenderSettings::describe(ParamBuilder& b) {
    b.number("exposure", exposure, 0.05f, 8.0f, "scale of the linear colour before sRGB encoding");
    b.flag("wireframe", wireframe,
           "draw the scene's triangles as lines (shows the tessellation the vertex fisheye needs)");
    b.flag("culling", culling,
           "leave out the objects outside each view (camera, cube faces, shadow maps): a "
           "speed-up only, the image is the same");
    b.flag("vertex_cache", vertexCache,
           "order each mesh's triangles for the GPU's vertex cache, so shared vertices are "
           "shaded once: a speed-up only, the same triangles are drawn");
    b.flag("lod", lod,
           "draw coarser spheres and cones (tree crowns, bushes, conifers) where they look "
           "small in a view, each only while its faces stay within half a pixel of the fine "
           "surface: a speed-up, outlines move by under half a pixel");
}

} // namespace pfx
