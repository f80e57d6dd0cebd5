// The limit reference's fetch taps (src/render/LimitReference.h), for its fragment
// pass (bench/fetch.frag) and its compute pass (bench/fetch.comp): TAP_SIDE x
// TAP_SIDE taps with the source's own filter on the block of pixels from TAP_FIRST
// to TAP_FIRST + TAP_SIDE - 1 round the pixel centred at `centre`, as a blur reads
// its neighbourhood, and their mean. `shift` 0.5 (a linear-filtered source) moves
// every tap to a texel corner, so that each blends four texels.

vec4 referenceTap(sampler2D source, vec2 uv) {
#if defined(REFERENCE_COMPUTE)
    return textureLod(source, uv, 0.0); // no derivatives in a compute shader (one level)
#else
    return texture(source, uv);
#endif
}

vec4 referenceTaps(sampler2D source, vec2 centre, vec2 texel, float shift) {
    vec4 sum = vec4(0.0);
    for (int j = 0; j < TAP_SIDE; ++j) {
        for (int i = 0; i < TAP_SIDE; ++i) {
            vec2 offset = vec2(float(i + (TAP_FIRST)), float(j + (TAP_FIRST))) + shift;
            sum += referenceTap(source, (centre + offset) * texel);
        }
    }
    return sum * (1.0 / float(TAP_SIDE * TAP_SIDE));
}
