// One triangle that covers the viewport; vUv is (0,0) at the bottom-left and
// (1,1) at the top-right of the screen. Drawn with no vertex buffer.

out vec2 vUv;

void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vUv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
