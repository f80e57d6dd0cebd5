#pragma once
/// Texture units, one table for the whole program so no two samplers of a
/// frame collide. Programs name their samplers' units in their ProgramDesc.

namespace pfx {

/// Units are per program: the lit scene's programs (phong and the effects'
/// objects drawn inside it) use kUnitSurfaces, kUnitAmbientOcclusion,
/// kUnitEnvironment and the kUnitShadow* units; full-screen passes reuse the
/// same numbers for their own inputs (every pass binds what it reads).
enum TextureUnit : int {
    kUnitSurfaces = 0,   ///< the park's surface texture array (every scene shader)
    kUnitSource = 1,     ///< the input image of a full-screen pass
    kUnitViewArray = 2,  ///< target view: array layer
    kUnitViewCube = 3,   ///< target view: cube face
    kUnitEnvironment = 4, ///< a cube map (the glass's environment, the fisheye's panorama)
    kUnitAmbientOcclusion = 5, ///< the camera view's AO (lit scene with ssao.view = lit)
    kUnitGDepth = 6,      ///< G-buffer: distance or planar depth (no pass reads both)
    kUnitGDiffuse = 7,    ///< G-buffer: diffuse colour
    kUnitGNormal = 8,     ///< G-buffer: view-space normal
    kUnitGTangent = 9,    ///< G-buffer: view-space tangent
    kUnitEffect0 = 10,    ///< first unit an effect's full-screen passes use freely
    kUnitEffect1 = 11,
    kUnitEffect2 = 12,
    // The lit scene's shadow maps (shaders/common/shadow.glsl).
    kUnitShadowSpotDepth = 1,    ///< read as values (hard shadows)
    kUnitShadowSpotCompare = 2,  ///< compared by the hardware (PCF)
    kUnitShadowSpotMoments = 3,  ///< VSM moments
    kUnitShadowSunCompare = 6,   ///< the cascades' depth array, compared
    kUnitShadowSunMoments = 7,   ///< the cascades' moments array
    // Objects drawn into the lit scene.
    kUnitReliefColor = 8,        ///< relief walls: colour maps
    kUnitReliefMap = 9,          ///< relief walls: normal + depth maps
    kUnitHatchA = 10,            ///< hatching: tones 0, 1, 2 (the park's program, replaced)
    kUnitHatchB = 11,            ///< hatching: tones 3, 4, 5
    kUnitPaint = 12,             ///< the paint wall's current simulation texture
};

} // namespace pfx
