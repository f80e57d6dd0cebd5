// Phong lighting (ambient + diffuse + reflect-based specular) for the park's
// lights: point lights (the base mode uses exactly one), the sun (a
// directional light) and the spot lamp. Mirrored by pfx::LightsBlock;
// binding point 1.

#include "common/math.glsl"

#define MAX_POINT_LIGHTS 16

layout(std140) uniform Lights {
    vec4 uAmbient;       // rgb
    vec4 uSunDirection;  // xyz towards the sun, w = 1 when on
    vec4 uSunColor;      // rgb
    vec4 uSpotPosition;  // xyz, w = 1 when on
    vec4 uSpotDirection; // xyz cone axis, w = cos(outer angle)
    vec4 uSpotColor;     // rgb, w = cos(inner angle)
    vec4 uSpotRange;     // x = range (m)
    vec4 uPointPosition[MAX_POINT_LIGHTS]; // xyz, w = range (0 = unlimited)
    vec4 uPointColor[MAX_POINT_LIGHTS];
    ivec4 uLightCounts;  // x = point lights in use
    vec4 uSkyZenith;     // rgb
    vec4 uSkyHorizon;    // rgb
    vec4 uSkyGround;     // rgb
    vec4 uSkySun;        // rgb of the sun's disc in the sky
    vec4 uEmission;      // x = scale of lamp-glow materials' emission
};

struct PhongMaterial {
    vec3 ambient;  // reflectance of ambient light
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

// One light's diffuse + specular: L from the point towards the light, V towards the eye.
// Specular is Phong's reflect(-L, N) . V, not Blinn's half vector.
vec3 phongTerm(vec3 N, vec3 V, vec3 L, vec3 lightColor, PhongMaterial m) {
    float nDotL = dot(N, L);
    if (nDotL <= 0.0) {
        return vec3(0.0);
    }
    vec3 R = reflect(-L, N);
    float spec = pow(max(dot(R, V), 0.0), m.shininess);
    return lightColor * (m.diffuse * nDotL + m.specular * spec);
}

// Smooth falloff to zero at `range` (no falloff for range 0, as the assignment's single light).
float rangeFalloff(float dist, float range) {
    if (range <= 0.0) {
        return 1.0;
    }
    float x = saturate(1.0 - pow(dist / range, 4.0));
    return x * x / (1.0 + dist * dist * 0.05);
}

vec3 pointLight(int i, vec3 P, vec3 N, vec3 V, PhongMaterial m) {
    vec3 toLight = uPointPosition[i].xyz - P;
    float dist = length(toLight);
    return phongTerm(N, V, toLight / dist, uPointColor[i].rgb, m) *
           rangeFalloff(dist, uPointPosition[i].w);
}

vec3 sunLight(vec3 N, vec3 V, PhongMaterial m) {
    return phongTerm(N, V, uSunDirection.xyz, uSunColor.rgb, m);
}

// Cone factor of the spot lamp at P: 1 inside the inner angle, 0 outside the outer.
float spotCone(vec3 P) {
    vec3 fromLight = normalize(P - uSpotPosition.xyz);
    return smoothstep(uSpotDirection.w, uSpotColor.w, dot(fromLight, uSpotDirection.xyz));
}

vec3 spotLight(vec3 P, vec3 N, vec3 V, PhongMaterial m) {
    vec3 toLight = uSpotPosition.xyz - P;
    float dist = length(toLight);
    return phongTerm(N, V, toLight / dist, uSpotColor.rgb, m) * spotCone(P) *
           rangeFalloff(dist, uSpotRange.x);
}

vec3 ambientLight(PhongMaterial m) { return uAmbient.rgb * m.ambient; }

// Every light that is on, with per-light visibility factors (1 = unshadowed).
vec3 shadeLights(vec3 P, vec3 N, vec3 V, PhongMaterial m, float sunVisibility,
                 float spotVisibility) {
    vec3 c = ambientLight(m);
    for (int i = 0; i < uLightCounts.x; ++i) {
        c += pointLight(i, P, N, V, m);
    }
    if (uSunDirection.w > 0.5) {
        c += sunLight(N, V, m) * sunVisibility;
    }
    if (uSpotPosition.w > 0.5) {
        c += spotLight(P, N, V, m) * spotVisibility;
    }
    return c;
}
