// The simulation's full-screen quad (assignment, task 5): corners (-1,-1) and
// (1,1) in clip space as a 4-vertex triangle strip, drawn with no vertex
// buffer; texture coordinate (0,0) at the bottom-left and (1,1) at the
// top-right, so with viewport = texture size each fragment's interpolated
// coordinate is exactly its texel's centre (no half-texel shift, no flip).

out vec2 vTexcoord;

void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    vTexcoord = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
