// Final image: the linear HDR scene colour, exposure, sRGB encoding.

#include "common/frame.glsl"
#include "common/math.glsl"

uniform sampler2D uScene;
in vec2 vUv;
out vec4 fragColor;

void main() {
    vec3 c = texture(uScene, vUv).rgb * uFrameMisc.z;
    fragColor = vec4(linearToSrgb(c), 1.0);
}
