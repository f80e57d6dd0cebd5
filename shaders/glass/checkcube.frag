// The assignment's check of the environment map: a cube textured with the map,
// looked up along the direction from the cube's centre to the shaded point.
// With correctly oriented faces the image runs on across the cube's edges
// without a seam (roughly what the cube's walls would reflect); a wrongly
// oriented face shows as a jump at its edges.

#include "common/lens_cut.glsl"

uniform samplerCube uEnvironment;
uniform vec3 uCenter;

in vec3 vWorldPos;
in vec3 vNormal;
in vec3 vReflect;
in vec3 vRefractR;
in vec3 vRefractG;
in vec3 vRefractB;
in float vFresnel;

out vec4 fragColor;

void main() {
    cutBehindLens();
    fragColor = vec4(texture(uEnvironment, vWorldPos - uCenter).rgb, 1.0);
}
