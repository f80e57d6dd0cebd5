// decode() of the depth of field: the distance (m) from the distance
// texture's value, for the brief's 8-bit encoding or the float mode.

uniform vec2 uRange; // dmin, dmax (m)

float decode(vec4 texel) {
#ifdef DOF_FLOAT
    return texel.r;
#else
    return uRange.x + texel.r * (uRange.y - uRange.x);
#endif
}
