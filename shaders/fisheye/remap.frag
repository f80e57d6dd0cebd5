// Per-pixel fisheye (the improved mode of task 1): each pixel's lens
// position (units of half the viewport's shorter side) is inverted through
// the assignment's equisolid formula r = a sin(theta / 2) to a direction, which
// is looked up in the cube map rendered round the camera. Outside the image
// circle (r > a, beyond theta = 180 degrees) the image is black.

#include "common/frame.glsl"

uniform samplerCube uPanorama;
uniform float uLensA;

in vec2 vUv;
out vec4 fragColor;

void main() {
    float shorter = min(uViewport.x, uViewport.y);
    vec2 lens = (vUv * 2.0 - 1.0) * uViewport.xy / shorter;
    float r = length(lens);
    if (r > uLensA) {
        fragColor = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    float theta = 2.0 * asin(min(r / uLensA, 1.0));
    vec2 d = r > 1e-12 ? lens / r * sin(theta) : vec2(0.0);
    vec3 viewDir = vec3(d, -cos(theta));
    vec3 worldDir = mat3(uInvView) * viewDir;
    fragColor = vec4(texture(uPanorama, worldDir).rgb, 1.0);
}
