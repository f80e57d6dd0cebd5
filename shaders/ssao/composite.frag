// SSAO, final pass: the G-buffer's diffuse colour darkened in proportion to
// the AO (the assignment's result), or the AO alone as grey.

#include "common/frame.glsl"
#include "common/sky.glsl"

uniform sampler2D uAo;       // r: strength * AO, full resolution
uniform sampler2D uGDiffuse;
uniform sampler2D uGPlanar;  // planar depth (the far plane where nothing was drawn)
uniform int uShowAoOnly;

in vec2 vUv;
out vec4 fragColor;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (uShowAoOnly == 0 && texelFetch(uGPlanar, p, 0).r >= farPlane() * 0.999) {
        // No surface: the sky, as the lit scene shows it.
        vec4 view = uInvProj * vec4(vUv * 2.0 - 1.0, 1.0, 1.0);
        fragColor = vec4(skyColor(mat3(uInvView) * (view.xyz / view.w)), 1.0);
        return;
    }
    // (Read after the sky's test: the sky needs no AO.)
    float ao = clamp(texelFetch(uAo, p, 0).r, 0.0, 1.0);
    if (uShowAoOnly == 1) {
        // Shown on screen as the grey 1 - AO (present encodes linear to sRGB).
        fragColor = vec4(srgbToLinear(vec3(1.0 - ao)), 1.0);
    } else {
        fragColor = vec4(texelFetch(uGDiffuse, p, 0).rgb * (1.0 - ao), 1.0);
    }
}
