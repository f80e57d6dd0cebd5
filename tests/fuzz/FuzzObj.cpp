// Fuzz target: the OBJ loader (glass.model), through a file as the program reads it. Bad
// input must end in UsageError; a mesh that loads must be well formed (indices in range,
// finite positions and unit normals).

#include "core/Error.h"
#include "scene/ObjLoader.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("parkfx-fuzz-" + std::to_string(getpid()) + ".obj");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const pfx::MeshData mesh = pfx::loadObj(file);
        for (const std::uint32_t i : mesh.indices) {
            if (i >= mesh.vertices.size()) {
                __builtin_trap();
            }
        }
        for (const pfx::Vertex& v : mesh.vertices) {
            const float n =
                v.normal.x * v.normal.x + v.normal.y * v.normal.y + v.normal.z * v.normal.z;
            if (!std::isfinite(v.position.x + v.position.y + v.position.z) ||
                std::abs(n - 1.0f) > 1e-3f) {
                __builtin_trap();
            }
        }
    } catch (const pfx::UsageError&) {
    }
    std::error_code ec;
    std::filesystem::remove(file, ec); // nothing left behind in the temporary directory
    return 0;
}
