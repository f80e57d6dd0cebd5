// The relief search (Policarpo, Oliveira, Comba 2005; the assignment, task 7),
// twin of src/effects/relief/ReliefMath.h. The includer defines
// float reliefDepthAt(vec2 uv): the height field's depth there (0 = the
// outer surface, 1 = the deepest).

struct ReliefHit {
    float t;  // ray depth at the hit, 0..1 along A -> B
    vec2 uv;  // texture coordinate of the hit
};

// A: where the tangent-space view direction v (from the eye into the surface)
// meets depth 0, the surface's own coordinate; B: where it meets depth 1.
void reliefEntry(vec3 v, vec2 uv, float depthScale, out vec2 a, out vec2 b) {
    a = uv;
    b = uv + v.xy / max(-v.z, 1e-4) * depthScale;
}

// Linear search in `linearSteps` equal steps for the first point at or below
// the height field, then `binarySteps` halvings of that step.
ReliefHit reliefSearch(vec2 a, vec2 b, int linearSteps, int binarySteps) {
    float lo = 0.0;
    float hi = 1.0;
    float step = 1.0 / float(max(linearSteps, 1));
    for (int i = 1; i <= linearSteps; ++i) {
        float t = step * float(i);
        if (reliefDepthAt(mix(a, b, t)) <= t) {
            hi = t;
            lo = t - step;
            break;
        }
    }
    for (int i = 0; i < binarySteps; ++i) {
        float mid = 0.5 * (lo + hi);
        if (reliefDepthAt(mix(a, b, mid)) <= mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    ReliefHit h;
    h.t = hi;
    h.uv = mix(a, b, hi);
    return h;
}

// Self-shadowing (the improved mode): from the hit at depth t, climb towards
// the light (tangent-space direction l, l.z > 0) in `steps` steps; where the
// height field rises above the ray the hit is in its own shadow. Returns the
// light fraction (softened over a small depth difference).
float reliefSelfShadow(vec2 uv, float t, vec3 l, float depthScale, int steps) {
    if (l.z <= 0.0 || t <= 0.0) {
        return 1.0;
    }
    vec2 towards = l.xy / l.z * depthScale; // uv change per unit of depth climbed
    float lit = 1.0;
    for (int i = 1; i <= steps; ++i) {
        float d = t * (1.0 - float(i) / float(steps)); // the ray's depth after climbing
        float blocked = d - reliefDepthAt(uv + towards * (t - d)); // > 0: field above the ray
        lit = min(lit, 1.0 - clamp(blocked * 8.0, 0.0, 1.0));
    }
    return lit;
}
