// The sky dome: a sphere centred on the camera, projected like everything
// else (so the fisheye bends the sky too) and pushed just inside the far plane.

#include "common/projection.glsl"

layout(location = 0) in vec3 aPosition; // unit sphere

out vec3 vDirection;

void main() {
    vDirection = aPosition;
    vec3 viewDir = mat3(uView) * aPosition;
    gl_Position = projectToClip(viewDir * (farPlane() * 0.9));
}
