// The material of the mesh being drawn (Phong colours, shininess, texture).
// Mirrored by pfx::MaterialBlock; binding point 3, one range per material.

layout(std140) uniform Material {
    vec4 uMatAmbient;  // rgb
    vec4 uMatDiffuse;  // rgb, w = opacity
    vec4 uMatSpecular; // rgb, w = shininess
    vec4 uMatEmissive; // rgb
    vec4 uMatTexture;  // x = surface layer (-1 none), y = UV scale
};

uniform sampler2DArray uSurfaces; // the park's surface textures, one layer each

// Texture colour (linear; the layers are sRGB textures) at uv, white without a texture.
vec3 materialTexel(vec2 uv) {
    if (uMatTexture.x < 0.0) {
        return vec3(1.0);
    }
    return texture(uSurfaces, vec3(uv * uMatTexture.y, uMatTexture.x)).rgb;
}
