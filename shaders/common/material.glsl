// The material of the mesh being drawn (Phong colours, shininess, texture).
// Mirrored by pfx::MaterialBlock; binding point 3, one range per material.

layout(std140) uniform Material {
    vec4 uMatAmbient;  // rgb
    vec4 uMatDiffuse;  // rgb, w = opacity
    vec4 uMatSpecular; // rgb, w = shininess
    vec4 uMatEmissive; // rgb
    vec4 uMatTexture;  // x = surface layer (-1 none), y = UV scale, z = 1: lamp glow
};

uniform sampler2DArray uSurfaces; // the park's surface textures, one layer each

// Emitted light; lamp globes glow fully only while the lamp lights are on
// (uEmission comes from the Lights block: include lighting.glsl first).
vec3 materialEmission() {
    return uMatEmissive.rgb * (uMatTexture.z > 0.5 ? uEmission.x : 1.0);
}

// Texture colour (linear; the layers are sRGB textures) at uv, white without a texture.
// A second sample at another scale and angle is blended in, so large surfaces
// (the lawn, the avenues) show no visible grid of repeated tiles.
vec3 materialTexel(vec2 uv) {
    if (uMatTexture.x < 0.0) {
        return vec3(1.0);
    }
    vec2 st = uv * uMatTexture.y;
    vec2 st2 = mat2(0.8, -0.6, 0.6, 0.8) * st * 0.37 + vec2(0.31, 0.71);
    vec3 a = texture(uSurfaces, vec3(st, uMatTexture.x)).rgb;
    vec3 b = texture(uSurfaces, vec3(st2, uMatTexture.x)).rgb;
    return mix(a, b, 0.4);
}
