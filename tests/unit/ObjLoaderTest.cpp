#include "scene/ObjLoader.h"

#include "core/Error.h"
#include "scene/MeshGen.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

using namespace pfx;
namespace fs = std::filesystem;

namespace {

/// Eight corners of the unit cube and its six faces as quads, counter-clockwise from outside.
constexpr const char* kCubeObj = "# cube\n"
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                 "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                 "f 1 4 3 2\n"  // -Z
                                 "f 5 6 7 8\n"  // +Z
                                 "f 1 5 8 4\n"  // -X
                                 "f 2 3 7 6\n"  // +X
                                 "f 1 2 6 5\n"  // -Y
                                 "f 4 8 7 3\n"; // +Y

/// A fresh directory per test under the system's temporary directory, removed afterwards.
class ObjLoaderTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::random_device random;
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir_ = fs::temp_directory_path() /
               ("parkfx_obj_" + test + "_" + std::to_string(random()) + std::to_string(random()));
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path path = dir_ / name;
        std::ofstream out(path, std::ios::binary);
        out << text;
        return path;
    }

    /// Expects loadObj(path) to throw a UsageError naming the file (and `fragment`).
    static void expectRefused(const fs::path& path, const std::string& fragment = "") {
        try {
            (void)loadObj(path);
            ADD_FAILURE() << "loadObj accepted " << path;
        } catch (const UsageError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(path.filename().string()), std::string::npos) << what;
            EXPECT_NE(what.find(fragment), std::string::npos) << what;
        }
    }

    fs::path dir_;
};

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Unit normals and tangents, finite UVs, winding agreeing with the normals.
void expectUsable(const MeshData& mesh) {
    ASSERT_FALSE(mesh.indices.empty());
    for (const Vertex& v : mesh.vertices) {
        EXPECT_TRUE(finite(v.position) && finite(v.normal) && finite(glm::vec3(v.tangent)));
        EXPECT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
        EXPECT_EQ(std::abs(v.tangent.w), 1.0f);
    }
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[k]];
        const Vertex& b = mesh.vertices[mesh.indices[k + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[k + 2]];
        const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
        EXPECT_GT(glm::length(face), 0.0f);
        EXPECT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << "triangle " << k / 3;
    }
}

} // namespace

TEST_F(ObjLoaderTest, CubeWithoutNormalsOrUvs) {
    const MeshData mesh = loadObj(write("cube.obj", kCubeObj));
    EXPECT_EQ(mesh.triangleCount(), 12u);
    EXPECT_GE(mesh.vertices.size(), 8u);
    EXPECT_LE(mesh.vertices.size(), 36u);
    expectUsable(mesh);
    glm::vec2 uvMin{1e30f};
    glm::vec2 uvMax{-1e30f};
    for (const Vertex& v : mesh.vertices) {
        // Area-weighted normals of a corner shared by three faces point diagonally outwards
        // (not exactly along the diagonal: a corner is in one or two triangles of each face).
        const glm::vec3 diagonal = v.position - glm::vec3(0.5f);
        EXPECT_GT(glm::dot(v.normal, glm::normalize(diagonal)), 0.95f);
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_GT(v.normal[axis] * diagonal[axis], 0.0f);
        }
        uvMin = glm::min(uvMin, v.uv);
        uvMax = glm::max(uvMax, v.uv);
    }
    // Generated spherical UVs: v in [0, 1], u spreads (wrapped past 1 across the seam).
    EXPECT_GE(uvMin.y, 0.0f);
    EXPECT_LE(uvMax.y, 1.0f);
    EXPECT_GE(uvMin.x, 0.0f);
    EXPECT_LT(uvMax.x, 2.0f);
    EXPECT_GT(uvMax.x - uvMin.x, 0.25f);
    EXPECT_GT(uvMax.y - uvMin.y, 0.25f);
}

TEST_F(ObjLoaderTest, CrlfLineEndings) {
    std::string text = kCubeObj;
    for (std::size_t k = text.find('\n'); k != std::string::npos; k = text.find('\n', k + 2)) {
        text.replace(k, 1, "\r\n");
    }
    EXPECT_EQ(loadObj(write("crlf.obj", text)).triangleCount(), 12u);
}

TEST_F(ObjLoaderTest, FileNormalsAndUvsAreKept) {
    const std::string text = "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\n"
                             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                             "vn 0 0 2\n"
                             "f 1/1/1 2/2/1 3/3/1 4/4/1\n";
    const MeshData mesh = loadObj(write("quad.obj", text));
    EXPECT_EQ(mesh.triangleCount(), 2u);
    EXPECT_EQ(mesh.vertices.size(), 4u);
    expectUsable(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0.0f, 0.0f, 1.0f)); // normalised
        EXPECT_EQ(v.uv, glm::vec2(v.position.x / 2.0f, v.position.y));
        // Tangents come from the file's UVs: +u is +X.
        EXPECT_NEAR(v.tangent.x, 1.0f, 1e-6f);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
}

TEST_F(ObjLoaderTest, GeneratedSphereUvsDoNotStraddleTheSeam) {
    // A UV sphere written without normals or texture coordinates.
    const MeshData source = meshgen::sphere(3.0f, 32, 16);
    std::string text;
    for (const Vertex& v : source.vertices) {
        text += "v " + std::to_string(v.position.x) + " " + std::to_string(v.position.y + 5.0f) +
                " " + std::to_string(v.position.z) + "\n";
    }
    for (std::size_t k = 0; k < source.indices.size(); k += 3) {
        text += "f " + std::to_string(source.indices[k] + 1) + " " +
                std::to_string(source.indices[k + 1] + 1) + " " +
                std::to_string(source.indices[k + 2] + 1) + "\n";
    }
    const MeshData mesh = loadObj(write("sphere.obj", text));
    EXPECT_EQ(mesh.triangleCount(), source.triangleCount());
    expectUsable(mesh);
    const glm::vec3 centre{0.0f, 5.0f, 0.0f};
    for (const Vertex& v : mesh.vertices) {
        EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position - centre)), 0.98f);
    }
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        float lo = 10.0f;
        float hi = -10.0f;
        for (std::size_t c = 0; c < 3; ++c) {
            lo = std::min(lo, mesh.vertices[mesh.indices[k + c]].uv.x);
            hi = std::max(hi, mesh.vertices[mesh.indices[k + c]].uv.x);
        }
        EXPECT_LE(hi - lo, 0.5f) << "triangle " << k / 3;
    }
}

TEST_F(ObjLoaderTest, DegenerateTrianglesDropped) {
    const std::string text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
                             "f 1 2 3\n"
                             "f 1 3 4\n"
                             "f 1 2 5\n"  // collinear
                             "f 2 2 3\n"; // repeated corner
    const MeshData mesh = loadObj(write("degenerate.obj", text));
    EXPECT_EQ(mesh.triangleCount(), 2u);
    expectUsable(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
    }
    expectRefused(write("allDegenerate.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "degenerate");
}

TEST_F(ObjLoaderTest, MissingFile) {
    expectRefused(dir_ / "nothere.obj", "does not exist");
}

TEST_F(ObjLoaderTest, Directory) {
    fs::create_directories(dir_ / "folder.obj");
    expectRefused(dir_ / "folder.obj", "directory");
}

TEST_F(ObjLoaderTest, EmptyFile) {
    expectRefused(write("empty.obj", ""), "empty");
}

TEST_F(ObjLoaderTest, GarbageFile) {
    std::string bytes;
    std::mt19937 random(1234);
    for (int k = 0; k < 4096; ++k) {
        bytes += static_cast<char>(random() % 256);
    }
    expectRefused(write("garbage.obj", bytes));
    expectRefused(write("prose.obj", "This is not\na mesh at all.\n"));
}

TEST_F(ObjLoaderTest, NoTriangles) {
    expectRefused(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no triangles");
    expectRefused(write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\nf 1 2\n"),
                  "no triangles");
    expectRefused(write("comments.obj", "# nothing\n\n   \n"), "no triangles");
}

TEST_F(ObjLoaderTest, ParseErrorsCarryTinyobjText) {
    expectRefused(write("zeroIndex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "parse");
    expectRefused(write("words.obj", "v 0 0 0\nf a b c\n"), "parse");
}

TEST_F(ObjLoaderTest, OutOfRangeIndices) {
    expectRefused(write("vertex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"), "vertex 7");
    expectRefused(write("normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n"), "normal");
    expectRefused(write("texcoord.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/3 2/3 3/3\n"),
                  "texture coordinate");
}

TEST_F(ObjLoaderTest, TooManyTrianglesRefusedQuickly) {
    // One polygon of kMaxObjTriangles + 3 corners: kMaxObjTriangles + 1 triangles, 8 MB of text.
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    text.reserve(text.size() + 2 * (kMaxObjTriangles + 3) + 1);
    for (std::size_t k = 0; k < kMaxObjTriangles + 3; ++k) {
        text += " 1";
    }
    text += "\n";
    const fs::path path = write("huge.obj", text);
    const auto start = std::chrono::steady_clock::now();
    expectRefused(path, "more than");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 10.0);
}

TEST_F(ObjLoaderTest, NormalizeToSize) {
    MeshData mesh = loadObj(write("cube.obj", kCubeObj));
    meshgen::transform(mesh, glm::mat4{glm::vec4(4, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                       glm::vec4(0, 0, 2, 0), glm::vec4(3, 7, -1, 1)});
    normalizeToSize(mesh, 2.0f);
    const Bounds b = mesh.bounds();
    EXPECT_NEAR(b.min.x, -1.0f, 1e-5f);
    EXPECT_NEAR(b.max.x, 1.0f, 1e-5f);
    EXPECT_NEAR(b.min.y, -0.25f, 1e-5f);
    EXPECT_NEAR(b.max.y, 0.25f, 1e-5f);
    EXPECT_NEAR(b.min.z, -0.5f, 1e-5f);
    EXPECT_NEAR(b.max.z, 0.5f, 1e-5f);
    expectUsable(mesh);
    EXPECT_THROW(normalizeToSize(mesh, 0.0f), UsageError);
    MeshData empty;
    normalizeToSize(empty, 1.0f);
    EXPECT_TRUE(empty.vertices.empty());
}
