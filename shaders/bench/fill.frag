// The limit reference's fill pass (src/render/LimitReference.h): a constant,
// no fetches, so its time is what writing the target's pixels costs.

uniform vec4 uValue;

out vec4 fragColor;

void main() {
    fragColor = uValue;
}
