// parkfx's program binary cache (gl/ProgramCache.h) on the test's driver:
// - a miss compiles and stores, a hit loads and compiles nothing, and a program loaded
//   from the cache draws what the compiled one drew (a small program; then the whole
//   `all` preset, whose image must be byte-for-byte the same from cached programs);
// - a stale entry (the source changed), an entry of another driver, a corrupt file
//   (short, garbled, a bad checksum, not a cache file at all) and a binary the driver
//   refuses are each counted as such, compiled from source, drawn right and stored again;
// - a cache folder that cannot be made is reported, and the programs still build.
// Every case checks what was drawn, so a cache that loaded a wrong or stale program fails.

#include "GlTestSupport.h"

#include "gl/Framebuffer.h"
#include "gl/ProgramCache.h"
#include "gl/ShaderLibrary.h"
#include "gl/Texture.h"
#include "gl/VertexArray.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace pfx::test {
namespace {

namespace fs = std::filesystem;

/// A full-screen triangle that writes the colour its source names.
std::shared_ptr<gl::MemoryShaderFiles> fillShaders(const std::string& color) {
    return std::make_shared<gl::MemoryShaderFiles>(
        std::map<std::string, std::string>{{"test/fill.vert",
                                            "void main() {\n"
                                            "    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0,\n"
                                            "                  gl_VertexID == 2 ? 3.0 : -1.0);\n"
                                            "    gl_Position = vec4(p, 0.0, 1.0);\n"
                                            "}\n"},
                                           {"test/fill.frag", "uniform float uScale;\n"
                                                              "out vec4 fragColor;\n"
                                                              "void main() { fragColor = vec4(" +
                                                                  color + ", 1.0) * uScale; }\n"}},
        "test shaders");
}

gl::ProgramDesc fillDesc() {
    gl::ProgramDesc desc("cache-test fill", "test/fill.vert", "test/fill.frag");
    desc.addUniform("uScale");
    return desc;
}

class ProgramCacheTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        context();
        dir = fs::temp_directory_path() /
              ("parkfx-program-cache-" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
               std::to_string(getpid()));
        fs::remove_all(dir);
        if (!context().info().hasProgramBinary) {
            GTEST_SKIP() << "this driver offers no program binary format";
        }
    }
    void TearDown() override {
        context().setProgramCache(nullptr);
        std::error_code ec;
        fs::remove_all(dir, ec);
        GlTest::TearDown();
    }

    std::shared_ptr<gl::ProgramCache> newCache(const std::string& driver = "") const {
        return std::make_shared<gl::ProgramCache>(
            dir, driver.empty() ? gl::driverIdentity(context().info()) : driver);
    }

    /// Builds the fill program from `files` with `cache` and returns the colour it draws
    /// (uScale 1), red, green and blue 0..255.
    static std::array<int, 3> drawWith(const std::shared_ptr<gl::MemoryShaderFiles>& files,
                                       const std::shared_ptr<gl::ProgramCache>& cache) {
        gl::ShaderLibrary library(files, context().info().shaderTarget(), cache);
        const gl::ProgramDesc desc = fillDesc();
        const gl::Program& program = library.get(desc);
        gl::Texture2D target({4, 4}, GL_RGBA8);
        const gl::Framebuffer fb = gl::Framebuffer::forColor("cache test", target);
        fb.bindWithViewport({4, 4});
        const gl::VertexArray vao = gl::VertexArray::create();
        vao.bind();
        program.use();
        gl::Uniform<float> scale;
        scale.slot = 0; // uScale, the desc's one uniform
        program.set(scale, 1.0f);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        std::array<std::uint8_t, 4 * 4 * 4> pixels{};
        fb.readPixels({4, 4}, pixels.data());
        gl::Framebuffer::bindDefault();
        return {pixels[0], pixels[1], pixels[2]};
    }

    std::string fileOfFill() const { return newCache()->fileOf(fillDesc().key()).string(); }

    fs::path dir;
};

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const fs::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << bytes;
}

constexpr std::array<int, 3> kRed{255, 0, 0};
constexpr std::array<int, 3> kGreen{0, 255, 0};

TEST_F(ProgramCacheTest, AMissCompilesAndStoresAndAHitLoadsWhatDrawsTheSame) {
    auto first = newCache();
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), first), kRed);
    EXPECT_EQ(first->counts().missing, 1);
    EXPECT_EQ(first->counts().stored, 1);
    EXPECT_TRUE(fs::exists(fileOfFill()));

    auto second = newCache();
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), second), kRed);
    EXPECT_EQ(second->counts().loaded, 1) << second->summary();
    EXPECT_EQ(second->counts().stored, 0) << "a hit compiles and stores nothing";
    EXPECT_EQ(second->summary().rfind("1 loaded, 0 compiled", 0), 0u) << second->summary();
}

TEST_F(ProgramCacheTest, AStaleEntryIsCompiledFromTheNewSourceAndStoredAgain) {
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), newCache()), kRed);
    const std::string before = readAll(fileOfFill());

    auto changed = newCache();
    EXPECT_EQ(drawWith(fillShaders("0.0, 1.0, 0.0"), changed), kGreen)
        << "the old source's binary was used";
    EXPECT_EQ(changed->counts().stale, 1) << changed->summary();
    EXPECT_EQ(changed->counts().stored, 1);
    EXPECT_TRUE(readAll(fileOfFill()) != before) << "the entry was not written again";

    auto again = newCache();
    EXPECT_EQ(drawWith(fillShaders("0.0, 1.0, 0.0"), again), kGreen);
    EXPECT_EQ(again->counts().loaded, 1) << again->summary();
}

TEST_F(ProgramCacheTest, AnEntryOfAnotherDriverIsNotUsed) {
    auto other = newCache("Other vendor | Other GPU | 4.6 other 1.2.3");
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), other), kRed);
    EXPECT_EQ(other->counts().stored, 1);

    auto ours = newCache();
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), ours), kRed);
    EXPECT_EQ(ours->counts().otherIdentity, 1) << ours->summary();
    EXPECT_EQ(ours->counts().loaded, 0);
    EXPECT_EQ(ours->counts().stored, 1) << "replaced by this driver's";

    auto next = newCache();
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), next), kRed);
    EXPECT_EQ(next->counts().loaded, 1) << next->summary();
}

TEST_F(ProgramCacheTest, ACorruptFileIsCompiledAgainNeverTrusted) {
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), newCache()), kRed);
    const std::string good = readAll(fileOfFill());
    ASSERT_GT(good.size(), 64u);

    std::string flipped = good; // one byte of the binary changed: the checksum fails
    flipped[flipped.size() - 7] = static_cast<char>(flipped[flipped.size() - 7] ^ 0x5a);
    const std::map<std::string, std::string> damaged = {
        {"empty", ""},
        {"cut in its header", good.substr(0, 20)},
        {"cut in its binary", good.substr(0, good.size() - 9)},
        {"a byte of its binary flipped", flipped},
        {"one byte too many", good + "x"},
        {"not a cache file", "P6\n4 4\n255\n" + std::string(48, '\x7f')},
    };
    for (const auto& [what, bytes] : damaged) {
        SCOPED_TRACE(what);
        writeAll(fileOfFill(), bytes);
        auto cache = newCache();
        EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), cache), kRed);
        EXPECT_EQ(cache->counts().corrupt, 1) << cache->summary();
        EXPECT_EQ(cache->counts().loaded, 0);
        EXPECT_EQ(cache->counts().stored, 1);
        EXPECT_TRUE(readAll(fileOfFill()) == good) << "the entry was not written again";
    }
}

TEST_F(ProgramCacheTest, ABinaryTheDriverRefusesIsCompiledFromSource) {
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), newCache()), kRed);
    // A well-formed entry of the right driver and source whose binary is garbage: only the
    // driver can tell.
    auto cache = newCache();
    const auto files = fillShaders("1.0, 0.0, 0.0");
    const std::optional<gl::ProgramBinary> real = [&] {
        const gl::ExpandedShader vs =
            gl::expandShader(*files, "test/fill.vert", {}, context().info().shaderTarget());
        const gl::ExpandedShader fs =
            gl::expandShader(*files, "test/fill.frag", {}, context().info().shaderTarget());
        const std::uint64_t hash = gl::hashSources({vs.text, fs.text});
        auto binary = cache->load(fillDesc().key(), hash);
        if (binary) {
            gl::ProgramBinary garbage{binary->format,
                                      std::vector<std::uint8_t>(binary->bytes.size(), 0xab)};
            cache->store(fillDesc().key(), hash, garbage);
        }
        return binary;
    }();
    ASSERT_TRUE(real.has_value()) << "the entry just stored does not load: " << cache->summary();

    auto refusing = newCache();
    EXPECT_EQ(drawWith(files, refusing), kRed);
    EXPECT_EQ(refusing->counts().refused, 1) << refusing->summary();
    EXPECT_EQ(refusing->counts().loaded, 0);
    EXPECT_EQ(refusing->counts().stored, 1);
    EXPECT_NE(refusing->summary().find("1 refused by the driver"), std::string::npos)
        << refusing->summary();
}

TEST_F(ProgramCacheTest, AFolderThatCannotBeMadeIsReportedAndTheProgramsStillBuild) {
    writeAll(dir, "a file where the folder should be"); // dir is a plain file now
    auto cache =
        std::make_shared<gl::ProgramCache>(dir / "programs", gl::driverIdentity(context().info()));
    EXPECT_EQ(drawWith(fillShaders("1.0, 0.0, 0.0"), cache), kRed);
    EXPECT_EQ(cache->counts().storeFailed, 1);
    EXPECT_NE(cache->problem().find((dir / "programs").string()), std::string::npos)
        << cache->problem();
    fs::remove(dir);
}

TEST_F(ProgramCacheTest, TheAllPresetFromCachedProgramsIsTheSameImage) {
    const CameraPose camera = findPreset("all").camera.value_or(CameraPose{});
    context().setProgramCache(newCache());
    auto compiled = makeRenderer(findPreset("all"), {});
    const Image fromSource = renderImage(*compiled, {96, 72}, camera, 2);
    const gl::ProgramCache::Counts first = context().programCache()->counts();
    // Each program is stored at its link, and again after the first frame where the
    // driver's binary changed with its first draws (these are the ones loaded below).
    const int storedAgain = context().programCache()->storedAgain();
    const int programs = first.stored - storedAgain;
    compiled.reset();
    EXPECT_GT(programs, 20) << context().programCache()->summary();
    EXPECT_LE(storedAgain, programs);
    EXPECT_EQ(first.loaded, 0);

    context().setProgramCache(newCache());
    auto cached = makeRenderer(findPreset("all"), {});
    const Image fromCache = renderImage(*cached, {96, 72}, camera, 2);
    const gl::ProgramCache::Counts second = context().programCache()->counts();
    EXPECT_EQ(second.loaded, programs) << context().programCache()->summary();
    EXPECT_EQ(second.stored, 0) << "a loaded program was stored again: "
                                << context().programCache()->summary();
    EXPECT_EQ(differingFraction(fromSource, fromCache), 0.0);
}

} // namespace
} // namespace pfx::test
