// The sky while hatching: blank paper (with sky.vert, which projects the dome).

#include "common/lens_cut.glsl"

uniform vec3 uPaper;

in vec3 vDirection;
out vec4 fragColor;

void main() {
    cutBehindLens();
    fragColor = vec4(uPaper, 1.0);
}
