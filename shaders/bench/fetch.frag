// The limit reference's fetch pass (src/render/LimitReference.h): the taps of
// common/reference_taps.glsl round this pixel; their mean is the output, so none
// can be dropped.

#include "common/reference_taps.glsl"

uniform sampler2D uSource;
uniform vec2 uTexel;  // 1 / the source's size
uniform float uShift; // texels

out vec4 fragColor;

void main() {
    fragColor = referenceTaps(uSource, gl_FragCoord.xy, uTexel, uShift);
}
