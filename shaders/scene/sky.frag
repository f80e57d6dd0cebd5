// The sky's colour along the dome's direction.

#include "common/lens_cut.glsl"
#include "common/sky.glsl"

in vec3 vDirection;
out vec4 fragColor;

void main() {
    cutBehindLens();
    fragColor = vec4(skyColor(vDirection), 1.0);
}
