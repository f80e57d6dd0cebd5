// Depth-only shadow map (plain and PCF modes): the depth buffer is the map.

in vec3 vWorldPos;

void main() {}
