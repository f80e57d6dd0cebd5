// The sky's colour in a world direction: a vertical gradient, a soft glow
// around the sun and the sun's disc. Used by the sky dome, so the cube-map
// faces and every reflection see the same sky.

#include "common/lighting.glsl"

vec3 skyColor(vec3 dir) {
    dir = normalize(dir);
    float up = dir.y;
    vec3 sky = mix(uSkyHorizon.rgb, uSkyZenith.rgb, pow(saturate(up), 0.45));
    vec3 below = mix(uSkyHorizon.rgb, uSkyGround.rgb, saturate(-up * 4.0));
    vec3 c = up >= 0.0 ? sky : below;
    float s = max(dot(dir, uSunDirection.xyz), 0.0);
    c += uSkySun.rgb * (pow(s, 8.0) * 0.15 + pow(s, 96.0) * 0.5);
    c += uSkySun.rgb * smoothstep(0.9994, 0.9997, s) * 6.0;
    return c;
}
