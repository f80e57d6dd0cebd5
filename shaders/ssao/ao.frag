// Screen-space ambient occlusion (task 8), pass 2: one fragment per block of
// dX x dY pixels (the target is the block grid, so the work really runs on
// fewer pixels). The block's representative pixel (its centre) computes it.
//
// Height-field method (the assignment's): the depth map is a height field over the screen: a point is
// (x, y) in pixels and height h = -depth * s (s, the normalisation, in pixels
// per metre). Around the G-buffer normal, in that space, a hemisphere of
// radius R pixels whose base contains the G-buffer tangent; N rays in it
// (the kernel, turned by a random angle per block), each marched in steps
// over the screen; a ray hits when the height map rises above it.
// AO = hits / rays. Improved methods: hits weighted by how soon the ray hits
// (with a range check), and a normal-oriented hemisphere in view space (metres).

#include "common/frame.glsl"
#include "common/math.glsl"

uniform sampler2D uGPlanar;  // planar depth -z (m), filtered linearly
uniform sampler2D uGNormal;  // view-space normal
uniform sampler2D uGTangent; // view-space tangent
uniform ivec2 uBlock;        // dX, dY
uniform int uRays;
uniform int uSteps;
uniform float uRadius;       // R, pixels (height-field methods)
uniform float uWorldRadius;  // metres (view-space method)
uniform float uDepthScale;   // s: pixels per metre of depth
uniform float uBias;         // pixels of height (metres for the view-space method)
uniform int uMethod;         // 0 height field, 1 distance-weighted, 2 view-space hemisphere
uniform vec3 uKernel[128];   // unit directions round +Z; by azimuth for the height field

// March steps read at once (a pure speed-up: the result is the same for any value).
#ifndef AO_BATCH
#define AO_BATCH 4
#endif
const int kAoBatch = AO_BATCH;
// The height field's rays from each pixel's own start in the kernel (sorted by azimuth),
// so that neighbouring pixels march nearly the same way at each turn of the loop (a pure
// speed-up: the hits are counted, and a count does not depend on the order).
#ifndef AO_COHERENT
#define AO_COHERENT 1
#endif

out vec2 fragAo; // r: AO (occluded fraction), g: planar depth of the representative pixel

float planarDepth(ivec2 p) { return texelFetch(uGPlanar, p, 0).r; }

// The height map between pixel centres (bilinear): far from the camera, the
// ground's depth changes by metres from one row to the next, and a ray point
// compared with its nearest pixel would see false steps. Level 0 named: the reads
// sit in the march's loop, whose rays end pixel by pixel, where implicit
// derivatives are undefined (the target has no other level).
float planarDepthAt(vec2 p, ivec2 size) { return textureLod(uGPlanar, p / vec2(size), 0.0).r; }

// A rotation angle per block (the rays' random directions differ block to block).
float blockAngle(ivec2 b) {
    uint h = uint(b.x) * 1973u + uint(b.y) * 9277u + 26699u;
    h = (h ^ (h >> 16)) * 0x45d9f3bu;
    h = (h ^ (h >> 16)) * 0x45d9f3bu;
    h ^= h >> 16;
    return float(h & 0xffffu) / 65536.0 * 2.0 * kPi;
}

// The kernel direction k in the frame (t, b, n), turned round n by the angle
// whose cosine and sine are cs.
vec3 orient(vec3 k, vec3 t, vec3 b, vec3 n, vec2 cs) {
    vec2 xy = vec2(cs.x * k.x - cs.y * k.y, cs.y * k.x + cs.x * k.y);
    return t * xy.x + b * xy.y + n * k.z;
}

// Height-field AO (plain and distance-weighted).
// first: the pixel's first ray (AO_COHERENT).
float heightFieldAo(ivec2 rep, float z, vec3 nV, vec3 tV, ivec2 size, vec2 cs, int first) {
    // Focal lengths in pixels, and the pixel's offset from the image centre.
    vec2 f = vec2(uProj[0][0], uProj[1][1]) * vec2(size) * 0.5;
    vec2 c = vec2(rep) + 0.5 - vec2(size) * 0.5;
    // The view-space normal and tangent in height-field space (u, v in pixels,
    // h = s Z): with J = d(u, v, h) / d(X, Y, Z) = [[f/z, 0, c.x/z], [0, f/z, c.y/z],
    // [0, 0, s]] at planar depth z, vectors map by J and normals by J^-T.
    vec3 n = normalize(vec3(nV.xy * z / f, (nV.z - dot(c / f, nV.xy)) / uDepthScale));
    vec3 t = vec3((tV.xy * f + c * tV.z) / z, tV.z * uDepthScale);
    t = t - n * dot(n, t);
    t = dot(t, t) > 1e-12 ? normalize(t) : normalize(cross(n, abs(n.x) < 0.9 ? vec3(1, 0, 0)
                                                                                 : vec3(0, 1, 0)));
    vec3 b = cross(n, t);
    vec3 p = vec3(vec2(rep) + 0.5, -z * uDepthScale);
    float occlusion = 0.0;
    for (int j = 0; j < uRays; ++j) {
#if AO_COHERENT
        int i = j - first < 0 ? j - first + uRays : j - first;
#else
        int i = j;
#endif
        vec3 w = orient(uKernel[i], t, b, n, cs);
        // The march, kAoBatch steps at a time: their reads are issued together
        // (they do not depend on each other), then the steps are taken in order,
        // exactly as one at a time would (same points, same first hit).
        bool done = false;
        for (int s0 = 1; s0 <= uSteps && !done; s0 += kAoBatch) {
            float along[kAoBatch];
            vec3 q[kAoBatch];
            float h[kAoBatch];
            for (int k = 0; k < kAoBatch; ++k) {
                along[k] = float(s0 + k) / float(uSteps);
                q[k] = p + w * uRadius * along[k];
                h[k] = -planarDepthAt(q[k].xy, size) * uDepthScale;
            }
            for (int k = 0; k < kAoBatch && !done; ++k) {
                // Off the screen: floor(q) outside 0..size-1, compared as floats (the
                // same test without a rounding and a conversion a step).
                if (s0 + k > uSteps || any(lessThan(q[k].xy, vec2(0.0))) ||
                    any(greaterThanEqual(q[k].xy, vec2(size)))) {
                    done = true; // the ray's end, or it left the screen: nothing known, no hit
                } else if (h[k] - q[k].z > uBias) {
                    if (uMethod == 1) {
                        // Distance-weighted: nearer hits occlude more; an occluder far
                        // above the ray (another object in front) does not count.
                        occlusion += h[k] - q[k].z < 2.0 * uRadius ? 1.0 - along[k] * along[k]
                                                                   : 0.0;
                    } else {
                        occlusion += 1.0;
                    }
                    done = true;
                }
            }
        }
    }
    return occlusion / float(uRays);
}

// Normal-oriented hemisphere in view space (the improved comparison).
float viewSpaceAo(ivec2 rep, float z, vec3 nV, vec3 tV, ivec2 size, vec2 cs) {
    vec2 ndc = (vec2(rep) + 0.5) / vec2(size) * 2.0 - 1.0;
    vec3 p = vec3(ndc.x * z / uProj[0][0], ndc.y * z / uProj[1][1], -z);
    vec3 t = normalize(tV - nV * dot(nV, tV));
    vec3 b = cross(nV, t);
    float occlusion = 0.0;
    for (int i = 0; i < uRays; ++i) {
        float scale = mix(0.15, 1.0, pow(float(i + 1) / float(uRays), 2.0));
        vec3 s = p + orient(uKernel[i], t, b, nV, cs) * uWorldRadius * scale;
        vec4 clip = uProj * vec4(s, 1.0);
        vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
        ivec2 sp = ivec2(uv * vec2(size));
        if (any(lessThan(sp, ivec2(0))) || any(greaterThanEqual(sp, size))) {
            continue;
        }
        float sceneDepth = planarDepth(sp);
        float range = smoothstep(0.0, 1.0, uWorldRadius / max(abs(z - sceneDepth), 1e-4));
        occlusion += (sceneDepth < -s.z - uBias ? 1.0 : 0.0) * range;
    }
    return occlusion / float(uRays);
}

void main() {
    ivec2 size = ivec2(uViewport.xy);
    ivec2 block = ivec2(gl_FragCoord.xy);
    ivec2 rep = min(block * uBlock + uBlock / 2, size - 1);
    float z = planarDepth(rep);
    if (z >= farPlane() * 0.999 || z <= 1e-4) {
        fragAo = vec2(0.0, z); // the sky
        return;
    }
    vec3 nV = texelFetch(uGNormal, rep, 0).xyz;
    vec3 tV = texelFetch(uGTangent, rep, 0).xyz;
    float angle = blockAngle(block);
    vec2 cs = vec2(cos(angle), sin(angle)); // once a block, not once a ray
    // Ray k of the kernel (azimuths from -pi up, about evenly spaced) points at about
    // angle - pi + 2 pi (k + 1/2) / N here; taken at turn j = k + first of the loop, it
    // points within pi / N of -pi + 2 pi (j + 1/2) / N at every pixel.
    int first = int(angle / (2.0 * kPi) * float(uRays) + 0.5) % max(uRays, 1);
    float ao = uMethod == 2 ? viewSpaceAo(rep, z, nV, tV, size, cs)
                            : heightFieldAo(rep, z, nV, tV, size, cs, first);
    fragAo = vec2(ao, z);
}
