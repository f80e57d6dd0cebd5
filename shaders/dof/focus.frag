// Depth of field, pass 3: the focus distance d0, decoded from the distance
// texture at the focus pixel (the mouse cursor in the viewer) on the GPU, so
// the CPU never waits for a read-back. With a time constant it eases from the
// previous frame's value (the improved mode's smooth focus transitions).
// Mode 2: a distance given directly.

#include "dof/decode.glsl"

uniform sampler2D uDistance;
uniform sampler2D uPrevious; // 1x1: last frame's d0
uniform ivec2 uFocusPixel;
uniform int uMode;           // 0: at the pixel, 2: uFixedDistance
uniform float uFixedDistance;
uniform float uBlend;        // weight of the new value (1 = instant)
uniform int uFirst;          // no previous value yet

out vec4 fragFocus;

void main() {
    float d = uMode == 2 ? uFixedDistance : decode(texelFetch(uDistance, uFocusPixel, 0));
    float previous = texelFetch(uPrevious, ivec2(0), 0).r;
    fragFocus = vec4(uFirst == 1 ? d : mix(previous, d, uBlend), 0.0, 0.0, 1.0);
}
