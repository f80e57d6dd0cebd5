// Per-frame values shared by every shader: camera, projection, viewport, time.
// Mirrored by pfx::FrameBlock (src/render/Uniforms.h); binding point 0.

layout(std140) uniform Frame {
    mat4 uView;
    mat4 uProj;
    mat4 uViewProj;
    mat4 uInvView;
    mat4 uInvProj;
    vec4 uCameraPos;  // xyz world position, w = time (s)
    vec4 uViewport;   // width, height, 1/width, 1/height
    vec4 uProjection; // near, far, fisheye a, mode (0 perspective, 1 fisheye)
    vec4 uFrameMisc;  // x = dt (s), y = frame index, z = exposure, w = 0 camera, 1 other view
};

float frameTime() { return uCameraPos.w; }
float nearPlane() { return uProjection.x; }
float farPlane() { return uProjection.y; }
bool cameraView() { return uFrameMisc.w < 0.5; }
