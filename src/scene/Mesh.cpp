#include "scene/Mesh.h"

#include <glm/common.hpp>
#include <glm/vec4.hpp>

namespace pfx {

Bounds Bounds::transformed(const glm::mat4& m) const {
    Bounds result;
    if (empty()) {
        return result;
    }
    // The eight corners, transformed (m is affine); their box contains the transformed box.
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p{(corner & 1) != 0 ? max.x : min.x, (corner & 2) != 0 ? max.y : min.y,
                          (corner & 4) != 0 ? max.z : min.z};
        result.add(glm::vec3(m * glm::vec4(p, 1.0f)));
    }
    return result;
}

Bounds MeshData::bounds() const {
    Bounds result;
    for (const Vertex& v : vertices) {
        result.add(v.position);
    }
    return result;
}

} // namespace pfx
