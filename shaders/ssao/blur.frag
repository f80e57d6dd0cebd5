// SSAO pass 3: smoothing, one direction per pass (X, then Y), at full
// resolution. The first pass reads the block grid (each pixel takes its
// block's AO), so with the bilateral weights the blocks are upsampled
// without smearing across depth edges.
//   mode 0: no smoothing (just the blocks' values)
//   mode 1: Gaussian
//   mode 2: bilateral: Gaussian times depth similarity times normal similarity

#include "common/frame.glsl"

uniform sampler2D uAo;      // r: AO, g: planar depth of the value's pixel
uniform sampler2D uGPlanar; // full-resolution planar depth -z (m)
uniform sampler2D uGNormal; // full-resolution view-space normal
uniform ivec2 uInputShift;  // log2 of the input's block size (dX, dY), or (0, 0)
uniform ivec2 uDirection;   // (1, 0) or (0, 1)
uniform int uRadius;        // pixels
uniform int uMode;
uniform float uSharpness;   // bilateral: larger = crisper edges
uniform float uStrength;    // applied by the last pass: stored AO = strength * AO

out vec2 fragAo;

void main() {
    ivec2 size = ivec2(uViewport.xy);
    ivec2 p = ivec2(gl_FragCoord.xy);
    float z0 = texelFetch(uGPlanar, p, 0).r;
    vec3 n0 = texelFetch(uGNormal, p, 0).xyz;
    if (uMode == 0 || uRadius == 0) {
        fragAo = vec2(texelFetch(uAo, p >> uInputShift, 0).r * uStrength, z0);
        return;
    }
    if (uMode == 2 && n0 == vec3(0.0)) {
        // No surface here (the sky: the G-buffer's normal is cleared to zero): every tap's
        // normal similarity would be 0 and the loop end in the fallback below, so skip it.
        fragAo = vec2(texelFetch(uAo, p >> uInputShift, 0).r * uStrength, z0);
        return;
    }
    float sigma = max(float(uRadius) * 0.5, 0.5);
    // Each tap's weight as one exp2 of a sum of logarithms (two transcendentals a tap,
    // not four, and the depth scale divided once a pixel: they, not the taps, bound this
    // loop on a GPU):
    //   Gaussian exp(-0.5 i^2 / sigma^2) = exp2(i^2 gaussK),
    //   depth similarity exp(-dz^2) = exp2(-dz^2 log2(e)),
    //   normal similarity max(n.n0, 0)^(4 sharpness) = exp2(4 sharpness log2(n.n0)), 0 where
    //   the normals are 90 degrees or more apart.
    // (The blocks are powers of two, so the block of a pixel is a shift, not an integer
    // division.)
    const float kLog2E = 1.4426950408889634;
    float gaussK = -0.5 * kLog2E / (sigma * sigma);
    float depthK = 1.0 / max(z0 * 0.02 / uSharpness, 1e-4); // dz per metre of depth
    float normalK = 4.0 * uSharpness;
    float sum = 0.0;
    float weights = 0.0;
    for (int i = -uRadius; i <= uRadius; ++i) {
        ivec2 q = clamp(p + uDirection * i, ivec2(0), size - 1);
        vec2 v = texelFetch(uAo, q >> uInputShift, 0).rg;
        float exponent = float(i * i) * gaussK;
        bool facing = true;
        if (uMode == 2) {
            // The value's own depth (its block's representative in the first pass).
            float dz = (v.g - z0) * depthK;
            float c = dot(texelFetch(uGNormal, q, 0).xyz, n0);
            facing = c > 0.0;
            exponent += normalK * log2(max(c, 1e-30)) - dz * dz * kLog2E;
        }
        float w = facing ? exp2(exponent) : 0.0;
        sum += v.r * w;
        weights += w;
    }
    float ao = weights > 1e-6 ? sum / weights : texelFetch(uAo, p >> uInputShift, 0).r;
    fragAo = vec2(ao * uStrength, z0);
}
