// Variance shadow map (the assignment, task 6): the first two moments of the
// light's linear depth Z, M1 = Z and M2 = Z^2 + 0.25 (dFdx(Z)^2 + dFdy(Z)^2),
// in 32-bit floats. SHADOW_RADIAL (the spot light): Z = distance from the
// light / far. Otherwise (the sun's orthographic cascades): Z is the window
// depth, which an orthographic projection keeps linear.

uniform vec4 uLight; // xyz: the light's position, w: far (SHADOW_RADIAL)

in vec3 vWorldPos;
out vec2 fragMoments;

void main() {
#ifdef SHADOW_RADIAL
    float z = length(vWorldPos - uLight.xyz) / uLight.w;
#else
    float z = gl_FragCoord.z;
#endif
    float dx = dFdx(z);
    float dy = dFdy(z);
    fragMoments = vec2(z, z * z + 0.25 * (dx * dx + dy * dy));
}
