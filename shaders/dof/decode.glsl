// decode() of the depth of field: the distance (m) from the distance
// texture's value, for the assignment's 8-bit encoding or the float modes.
// DOF_GBUFFER: the G-buffer's depth target (r = distance), clamped to
// [dmin, dmax] as the assignment's encoding is (so the sky, at the far plane
// there, is at dmax as in the assignment's image; every surface is inside).

uniform vec2 uRange; // dmin, dmax (m)

float decode(vec4 texel) {
#if defined(DOF_GBUFFER)
    return clamp(texel.r, uRange.x, uRange.y);
#elif defined(DOF_FLOAT)
    return texel.r;
#else
    return uRange.x + texel.r * (uRange.y - uRange.x);
#endif
}

// The distance texture's texel at uv, nearest, clamped at the edges (the
// G-buffer's target is read by texel, whatever its sampler says).
vec4 distanceTexel(sampler2D tex, vec2 uv) {
#ifdef DOF_GBUFFER
    ivec2 size = textureSize(tex, 0);
    return texelFetch(tex, clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1), 0);
#else
    return texture(tex, uv);
#endif
}
