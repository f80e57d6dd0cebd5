// Shadows for every lit shader (task 6): the spot lamp's shadow map (plain,
// PCF or variance) and the sun's cascaded shadow maps (PCF or variance).
// Mirrored by pfx::ShadowBlock (src/effects/shadows/Shadows.h); binding 4.
// Everything is inside #ifdef SHADOWS (defined while the shadow effect is on).

#ifdef SHADOWS

layout(std140) uniform Shadow {
    mat4 uShadowSpotMatrix;    // world -> the spot light's clip space
    vec4 uShadowSpotParams;    // x: mode (0 off, 1 hard, 2 PCF, 3 VSM), y: normal offset (texels),
                         // z: far (m), w: one texel's angle (tan(fov/2) * 2 / size)
    vec4 uShadowSpotFilter;    // x: PCF kernel (taps a side), y: PCF radius (texels),
                         // z: VSM least variance (Z units), w: VSM light-bleeding reduction
    vec4 uShadowSpotLight;  // xyz: the light, w: VSM depth bias (Z units)
    mat4 uShadowSunMatrix[4];  // world -> each cascade's clip space
    vec4 uShadowSunSplits;     // planar camera depth where each cascade ends
    vec4 uShadowSunParams;     // x: mode (0 off, 1 PCF, 2 VSM), y: cascades, z: normal offset
                         // (texels), w: 1 = cascade debug colours
    vec4 uShadowSunFilter;     // x: PCF kernel, y: PCF radius, w: VSM light-bleeding reduction
    vec4 uShadowSunTexel[4];   // per cascade: x texel world size (m), y VSM bias, z VSM least
                         // variance (both in the cascade's Z units)
};

uniform sampler2D uSpotDepth;          // depth, read as values (hard)
uniform sampler2DShadow uSpotCompare;  // the same depth, compared by the hardware (PCF)
uniform sampler2D uSpotMoments;        // VSM: Z, Z^2 + derivative term
uniform sampler2DArrayShadow uSunCompare;
uniform sampler2DArray uSunMoments;

// The assignment's VSM: mu = M1, sigma^2 = M2 - M1^2 (at least minVariance),
// p_max(t) = sigma^2 / (sigma^2 + (t - mu)^2) for t > mu, fully lit otherwise;
// then the light-bleeding reduction linstep(amount, 1, p_max).
float chebyshevUpperBound(vec2 moments, float t, float minVariance, float bleed) {
    if (t <= moments.x) {
        return 1.0;
    }
    float variance = max(moments.y - moments.x * moments.x, minVariance);
    float d = t - moments.x;
    float p = variance / (variance + d * d);
    return bleed > 0.0 ? clamp((p - bleed) / (1.0 - bleed), 0.0, 1.0) : p;
}

// Percentage-closer filtering: a k x k grid of hardware depth comparisons
// (each itself a bilinear 2 x 2), `radius` texels apart.
float pcfSpot(vec3 coord, float kernel, float radius) {
    vec2 texel = radius / vec2(textureSize(uSpotCompare, 0));
    float h = (kernel - 1.0) * 0.5;
    float sum = 0.0;
    for (float y = -h; y <= h + 0.01; y += 1.0) {
        for (float x = -h; x <= h + 0.01; x += 1.0) {
            sum += texture(uSpotCompare, vec3(coord.xy + vec2(x, y) * texel, coord.z));
        }
    }
    return sum / (kernel * kernel);
}

float pcfSun(vec3 coord, float layer, float kernel, float radius) {
    vec2 texel = radius / vec2(textureSize(uSunCompare, 0).xy);
    float h = (kernel - 1.0) * 0.5;
    float sum = 0.0;
    for (float y = -h; y <= h + 0.01; y += 1.0) {
        for (float x = -h; x <= h + 0.01; x += 1.0) {
            sum += texture(uSunCompare, vec4(coord.xy + vec2(x, y) * texel, layer, coord.z));
        }
    }
    return sum / (kernel * kernel);
}

// The spot lamp's light fraction at world point P with normal N (1 = lit).
float spotShadow(vec3 P, vec3 N) {
    int mode = int(uShadowSpotParams.x);
    if (mode == 0) {
        return 1.0;
    }
    float dist = length(P - uShadowSpotLight.xyz);
    // Normal offset: move the lookup off the surface by a few texels' worth.
    vec3 q = P + N * uShadowSpotParams.y * uShadowSpotParams.w * dist;
    vec4 c = uShadowSpotMatrix * vec4(q, 1.0);
    if (c.w <= 0.0) {
        return 1.0;
    }
    vec3 coord = c.xyz / c.w * 0.5 + 0.5;
    if (any(lessThan(coord, vec3(0.0))) || any(greaterThan(coord, vec3(1.0)))) {
        return 1.0; // outside the map: outside the cone, which lights nothing there
    }
    if (mode == 1) {
        return coord.z <= texture(uSpotDepth, coord.xy).r ? 1.0 : 0.0;
    }
    if (mode == 2) {
        return pcfSpot(coord, uShadowSpotFilter.x, uShadowSpotFilter.y);
    }
    float z = length(q - uShadowSpotLight.xyz) / uShadowSpotParams.z; // linear: distance over far
    return chebyshevUpperBound(texture(uSpotMoments, coord.xy).rg, z - uShadowSpotLight.w,
                               uShadowSpotFilter.z, uShadowSpotFilter.w);
}

// Which cascade shades point P: by the camera's planar depth in the camera
// view (the split scheme), else the first cascade whose map covers P.
int sunCascade(vec3 P, float viewDepth, bool cameraView) {
    int count = int(uShadowSunParams.y);
    if (cameraView) {
        for (int i = 0; i < count - 1; ++i) {
            if (viewDepth <= uShadowSunSplits[i]) {
                return i;
            }
        }
        return count - 1;
    }
    for (int i = 0; i < count; ++i) {
        vec4 c = uShadowSunMatrix[i] * vec4(P, 1.0);
        if (all(lessThan(abs(c.xy), vec2(0.98)))) {
            return i;
        }
    }
    return count - 1;
}

// Debug colour of a cascade (red, green, blue, yellow).
vec3 cascadeColor(int i) {
    return i == 0 ? vec3(1.0, 0.3, 0.3)
         : i == 1 ? vec3(0.3, 1.0, 0.3)
         : i == 2 ? vec3(0.3, 0.4, 1.0)
                  : vec3(1.0, 1.0, 0.3);
}

// The sun's light fraction at P (1 = lit); viewDepth: planar depth in the view.
float sunShadow(vec3 P, vec3 N, float viewDepth, bool cameraView, out int cascade) {
    int mode = int(uShadowSunParams.x);
    cascade = 0;
    if (mode == 0) {
        return 1.0;
    }
    cascade = sunCascade(P, viewDepth, cameraView);
    vec3 q = P + N * uShadowSunParams.z * uShadowSunTexel[cascade].x;
    vec3 coord = (uShadowSunMatrix[cascade] * vec4(q, 1.0)).xyz * 0.5 + 0.5;
    if (any(lessThan(coord.xy, vec2(0.0))) || any(greaterThan(coord.xy, vec2(1.0))) ||
        coord.z > 1.0) {
        return 1.0; // beyond the shadowed distance
    }
    if (mode == 1) {
        return pcfSun(coord, float(cascade), uShadowSunFilter.x, uShadowSunFilter.y);
    }
    vec2 moments = texture(uSunMoments, vec3(coord.xy, float(cascade))).rg;
    return chebyshevUpperBound(moments, coord.z - uShadowSunTexel[cascade].y, uShadowSunTexel[cascade].z,
                               uShadowSunFilter.w);
}

#endif // SHADOWS
