// The filters of the bloom chain (Jimenez 2014, "Next Generation Post Processing
// in Call of Duty: Advanced Warfare"), shared by its passes. `texel` is one texel
// of the texture read, in uv units.

// The downsample's 13 bilinear taps round uv (a destination pixel's centre, a
// corner of four source texels), as five boxes of four taps: box[0] the inner one
// (taps at +-1 texel: the 4 x 4 texels under the pixel), box[1..4] the four corner
// ones (taps at 0 and +-2 texels), which overlap it and each other. 36 texels in all.
void downsampleBoxes(sampler2D source, vec2 uv, vec2 texel, out vec3 box[5]) {
    vec3 a = texture(source, uv + texel * vec2(-2.0, -2.0)).rgb;
    vec3 b = texture(source, uv + texel * vec2(0.0, -2.0)).rgb;
    vec3 c = texture(source, uv + texel * vec2(2.0, -2.0)).rgb;
    vec3 d = texture(source, uv + texel * vec2(-1.0, -1.0)).rgb;
    vec3 e = texture(source, uv + texel * vec2(1.0, -1.0)).rgb;
    vec3 f = texture(source, uv + texel * vec2(-2.0, 0.0)).rgb;
    vec3 g = texture(source, uv).rgb;
    vec3 h = texture(source, uv + texel * vec2(2.0, 0.0)).rgb;
    vec3 i = texture(source, uv + texel * vec2(-1.0, 1.0)).rgb;
    vec3 j = texture(source, uv + texel * vec2(1.0, 1.0)).rgb;
    vec3 k = texture(source, uv + texel * vec2(-2.0, 2.0)).rgb;
    vec3 l = texture(source, uv + texel * vec2(0.0, 2.0)).rgb;
    vec3 m = texture(source, uv + texel * vec2(2.0, 2.0)).rgb;
    box[0] = (d + e + i + j) * 0.25;
    box[1] = (a + b + f + g) * 0.25;
    box[2] = (b + c + g + h) * 0.25;
    box[3] = (f + g + k + l) * 0.25;
    box[4] = (g + h + l + m) * 0.25;
}

// The weight of each box: the inner 0.5, the corner ones 0.125 each.
float downsampleBoxWeight(int index) { return index == 0 ? 0.5 : 0.125; }

// The upsample's 3 x 3 tent round uv, one texel of the (smaller) texture read
// apart: weights 1 2 1 / 2 4 2 / 1 2 1, over 16.
vec3 upsampleTent(sampler2D source, vec2 uv, vec2 texel) {
    vec3 sum = 4.0 * texture(source, uv).rgb;
    sum += 2.0 * (texture(source, uv + vec2(texel.x, 0.0)).rgb +
                  texture(source, uv - vec2(texel.x, 0.0)).rgb +
                  texture(source, uv + vec2(0.0, texel.y)).rgb +
                  texture(source, uv - vec2(0.0, texel.y)).rgb);
    sum += texture(source, uv + texel).rgb + texture(source, uv - texel).rgb +
           texture(source, uv + vec2(texel.x, -texel.y)).rgb +
           texture(source, uv + vec2(-texel.x, texel.y)).rgb;
    return sum / 16.0;
}
