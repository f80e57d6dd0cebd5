// Hatching's outline (improved mode): silhouettes and creases found in the
// G-buffer, drawn in ink over the hatched image. An edge is where a
// neighbour `uWidth` pixels away is farther by more than uDepthThreshold of
// this pixel's distance (so the line lies on the nearer object), or its
// normal turns by more than the angle whose cosine is uNormalThreshold.

#include "common/math.glsl"

uniform sampler2D uSource;   // the hatched image
uniform sampler2D uGDistance; // distance (m)
uniform sampler2D uGNormal;  // view-space normal
uniform vec3 uInk;
uniform float uWidth;        // px
uniform float uDepthThreshold;
uniform float uNormalThreshold;

in vec2 vUv;
out vec4 fragColor;

float edgeTowards(ivec2 p, ivec2 q, float d, vec3 n) {
    ivec2 size = textureSize(uGDistance, 0);
    q = clamp(q, ivec2(0), size - 1);
    float dq = texelFetch(uGDistance, q, 0).r;
    vec3 nq = texelFetch(uGNormal, q, 0).xyz;
    float depthEdge = smoothstep(uDepthThreshold, 2.0 * uDepthThreshold,
                                 max(dq - d, 0.0) / max(d, 1e-3));
    float normalEdge = dot(n, n) > 0.5 && dot(nq, nq) > 0.5
                           ? smoothstep(uNormalThreshold, uNormalThreshold - 0.1, dot(n, nq))
                           : 0.0;
    return max(depthEdge, normalEdge);
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = texelFetch(uGDistance, p, 0).r;
    vec3 n = texelFetch(uGNormal, p, 0).xyz;
    int w = max(int(uWidth + 0.5), 1);
    float edge = 0.0;
    edge = max(edge, edgeTowards(p, p + ivec2(w, 0), d, n));
    edge = max(edge, edgeTowards(p, p + ivec2(-w, 0), d, n));
    edge = max(edge, edgeTowards(p, p + ivec2(0, w), d, n));
    edge = max(edge, edgeTowards(p, p + ivec2(0, -w), d, n));
    vec3 c = texelFetch(uSource, p, 0).rgb;
    fragColor = vec4(mix(c, uInk, edge), 1.0);
}
