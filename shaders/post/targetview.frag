// Shows any render target as an 8-bit image (the buffers panel and
// --dump-targets): value range [lo, hi] mapped to [0, 1], a channel choice,
// one layer of an array or one face of a cube map.

#include "common/math.glsl"

uniform sampler2D uSource2D;
uniform sampler2DArray uSourceArray;
uniform samplerCube uSourceCube;
uniform int uKind;      // 0 2D, 1 array layer, 2 cube face
uniform int uLayer;     // array layer or cube face
uniform int uChannels;  // 0 rgb, 1 r, 2 g, 3 b, 4 a, 5 rg as red/green
uniform vec2 uRange;    // lo, hi
uniform int uSrgb;      // 1: the source is linear colour, encode for display

in vec2 vUv;
out vec4 fragColor;

vec3 cubeDirection(int face, vec2 uv) {
    // The face as stored (its first row at the top), from the GL cube-map
    // face table: e.g. +X has s = -z, t = -y.
    vec2 p = uv * 2.0 - 1.0;
    if (face == 0) return vec3(1.0, p.y, -p.x);
    if (face == 1) return vec3(-1.0, p.y, p.x);
    if (face == 2) return vec3(p.x, 1.0, -p.y);
    if (face == 3) return vec3(p.x, -1.0, p.y);
    if (face == 4) return vec3(p.x, p.y, 1.0);
    return vec3(-p.x, p.y, -1.0);
}

void main() {
    vec4 v;
    if (uKind == 1) {
        v = texture(uSourceArray, vec3(vUv, float(uLayer)));
    } else if (uKind == 2) {
        v = texture(uSourceCube, cubeDirection(uLayer, vUv));
    } else {
        v = texture(uSource2D, vUv);
    }
    v = (v - uRange.x) / max(uRange.y - uRange.x, 1e-20);
    vec3 c;
    if (uChannels == 1) c = vec3(v.r);
    else if (uChannels == 2) c = vec3(v.g);
    else if (uChannels == 3) c = vec3(v.b);
    else if (uChannels == 4) c = vec3(v.a);
    else if (uChannels == 5) c = vec3(v.r, v.g, 0.0);
    else c = v.rgb;
    c = saturate(c);
    fragColor = vec4(uSrgb == 1 ? linearToSrgb(c) : c, 1.0);
}
