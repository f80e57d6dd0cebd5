// The limit reference's fill pass as a compute pass (src/render/LimitReference.h):
// a constant stored into every pixel of the image (IMAGE_FORMAT: its layout
// qualifier, e.g. rgba16f), no fetches.

layout(local_size_x = 8, local_size_y = 8) in;

uniform vec4 uValue;
layout(IMAGE_FORMAT, binding = 0) uniform writeonly image2D uTarget;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(uTarget)))) {
        return;
    }
    imageStore(uTarget, p, uValue);
}
