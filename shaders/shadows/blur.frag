// Separable Gaussian blur of the variance shadow map's moments (one direction
// per pass): filtering the moments is what makes VSM soft. SHADOW_ARRAY: one
// layer of the cascades' array.

#ifdef SHADOW_ARRAY
uniform sampler2DArray uMoments;
uniform int uLayer;
#else
uniform sampler2D uMoments;
#endif
uniform ivec2 uDirection;
uniform int uRadius;

out vec2 fragMoments;

vec2 momentsAt(ivec2 p) {
#ifdef SHADOW_ARRAY
    return texelFetch(uMoments, ivec3(p, uLayer), 0).rg;
#else
    return texelFetch(uMoments, p, 0).rg;
#endif
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
#ifdef SHADOW_ARRAY
    ivec2 size = textureSize(uMoments, 0).xy;
#else
    ivec2 size = textureSize(uMoments, 0);
#endif
    float sigma = max(float(uRadius) * 0.5, 0.5);
    vec2 sum = vec2(0.0);
    float weights = 0.0;
    for (int i = -uRadius; i <= uRadius; ++i) {
        float w = exp(-0.5 * float(i * i) / (sigma * sigma));
        sum += momentsAt(clamp(p + uDirection * i, ivec2(0), size - 1)) * w;
        weights += w;
    }
    fragMoments = sum / weights;
}
