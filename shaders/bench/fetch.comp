// The limit reference's fetch pass as a compute pass (src/render/LimitReference.h):
// the same taps as bench/fetch.frag for each pixel of an 8 x 8 work group, their
// mean stored into the RGBA8 image.

layout(local_size_x = 8, local_size_y = 8) in;

#define REFERENCE_COMPUTE 1
#include "common/reference_taps.glsl"

uniform sampler2D uSource;
uniform vec2 uTexel;  // 1 / the source's size
uniform float uShift; // texels
layout(rgba8, binding = 0) uniform writeonly image2D uTarget;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(uTarget)))) {
        return;
    }
    imageStore(uTarget, p, referenceTaps(uSource, vec2(p) + 0.5, uTexel, uShift));
}
