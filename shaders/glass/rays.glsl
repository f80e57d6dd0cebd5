// The glass's rays (task 2), shared by the per-vertex (the assignment's) and
// per-pixel shaders. n: unit normal, v: unit vector from the surface to the
// eye, d = <n, v>, r: the ratio of indices the assignment calls the refraction
// coefficient. CPU twin: src/effects/glass/GlassMath.h.

// The assignment's reflected ray.
vec3 reflectedRay(vec3 n, vec3 v) { return 2.0 * n * dot(n, v) - v; }

// The assignment's refracted ray (r d - sqrt(1 - r^2 (1 - d^2))) n - r v; a
// negative root argument is total internal reflection: the reflected ray.
vec3 refractedRay(vec3 n, vec3 v, float r) {
    float d = dot(n, v);
    float k = 1.0 - r * r * (1.0 - d * d);
    if (k < 0.0) {
        return reflectedRay(n, v);
    }
    return (r * d - sqrt(k)) * n - r * v;
}

// The assignment's Fresnel weight of the reflection, (1 - d)^2.
float squaredFresnel(float d) {
    float x = 1.0 - clamp(d, 0.0, 1.0);
    return x * x;
}

// Schlick's approximation, F0 from the index of refraction.
float schlickFresnel(float d, float ior) {
    float f0 = (ior - 1.0) / (ior + 1.0);
    f0 *= f0;
    float x = 1.0 - clamp(d, 0.0, 1.0);
    return f0 + (1.0 - f0) * x * x * x * x * x;
}
