// The sky's colour along the dome's direction.

#include "common/sky.glsl"

in vec3 vDirection;
out vec4 fragColor;

void main() {
    fragColor = vec4(skyColor(vDirection), 1.0);
}
