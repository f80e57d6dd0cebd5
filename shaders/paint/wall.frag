// The paint wall (assignment, task 5): on the face the simulation runs on, two
// fixed colours mixed by the brightness of this frame's simulation texel,
// sampled with trilinear filtering (its mipmaps are rebuilt after each step).
// Lit by the park's lights as an option; the box's other faces are the
// park's plaster. With GBUFFER it writes the G-buffer instead.

#include "common/frame.glsl"
#include "common/gbuffer.glsl"
#include "common/lens_cut.glsl"
#include "common/surface.glsl"

uniform sampler2D uPaint;
uniform vec3 uPaintColor;
uniform vec3 uWallColor;
uniform vec3 uPaintNormal; // world normal of the face the paint runs on
uniform int uLit;

in vec3 vWorldPos;
in vec3 vViewPos;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;

#ifndef GBUFFER
out vec4 fragColor;
#endif

void main() {
    cutBehindLens();
    vec3 N = normalize(vNormal);
    bool paintFace = dot(N, uPaintNormal) > 0.9;
    PhongMaterial m = parkMaterial(vUv);
    vec3 paint = mix(uWallColor, uPaintColor, texture(uPaint, vUv).r);
    if (paintFace) {
        m.ambient = paint;
        m.diffuse = paint;
        m.specular = vec3(0.05);
        m.shininess = 8.0;
    }
#ifdef GBUFFER
    writeGBuffer(vViewPos, m.diffuse, N, vTangent);
#else
    vec3 V = normalize(uCameraPos.xyz - vWorldPos);
    int cascade = 0;
    vec3 color = paintFace && uLit == 0
                     ? paint // the assignment: the two colours as they are
                     : shadeParkSurface(vWorldPos, N, V, m, -vViewPos.z, cascade);
    fragColor = vec4(color, 1.0);
#endif
}
