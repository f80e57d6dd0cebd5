// The RAII wrappers of src/gl: ownership and moves, texture round trips,
// framebuffer completeness errors, program build errors with file:line,
// and hot reload keeping the last good program.

#include "GlTestSupport.h"

#include "gl/Buffer.h"
#include "gl/Framebuffer.h"
#include "gl/GpuTimer.h"
#include "gl/ShaderError.h"
#include "gl/ShaderLibrary.h"

#include <cstring>

namespace pfx::test {
namespace {

using GlObjectsTest = GlTest;

TEST_F(GlObjectsTest, MovesTransferOwnershipAndDestructionDeletes) {
    const long textures = gl::liveObjects()[gl::ObjectType::Texture];
    {
        gl::Texture2D a({4, 4}, GL_RGBA8);
        EXPECT_NE(a.id(), 0u);
        EXPECT_EQ(gl::liveObjects()[gl::ObjectType::Texture], textures + 1);
        const GLuint id = a.id();
        gl::Texture2D b = std::move(a);
        EXPECT_EQ(a.id(), 0u);
        EXPECT_EQ(b.id(), id);
        EXPECT_EQ(gl::liveObjects()[gl::ObjectType::Texture], textures + 1);
        b = gl::Texture2D({8, 8}, GL_R32F); // the old one is deleted by the assignment
        EXPECT_EQ(gl::liveObjects()[gl::ObjectType::Texture], textures + 1);
        EXPECT_EQ(glIsTexture(id), GL_FALSE);
    }
    EXPECT_EQ(gl::liveObjects()[gl::ObjectType::Texture], textures);
}

TEST_F(GlObjectsTest, AUniformBlockIsUploadedAgainOnlyWhenItChanged) {
    struct Block {
        glm::vec4 a{1.0f, 2.0f, 3.0f, 4.0f};
    };
    gl::UniformBlock<Block> block(0);
    EXPECT_TRUE(block.uploadIfChanged(Block{})) << "the first upload";
    EXPECT_FALSE(block.uploadIfChanged(Block{})) << "the same block again";
    const Block changed{{1.0f, 2.0f, 3.0f, 5.0f}};
    EXPECT_TRUE(block.uploadIfChanged(changed));
    const std::vector<std::byte> stored = block.buffer().read();
    ASSERT_EQ(stored.size(), sizeof(Block));
    EXPECT_EQ(std::memcmp(stored.data(), &changed, sizeof(Block)), 0);
    block.upload(changed);
    EXPECT_FALSE(block.uploadIfChanged(changed)) << "upload() counts as the last upload";
}

TEST_F(GlObjectsTest, TextureUploadReadsBackExactly) {
    std::vector<std::uint8_t> pixels(16 * 8 * 4);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        pixels[i] = static_cast<std::uint8_t>(i * 37 + 11);
    }
    gl::Texture2D t({16, 8}, GL_RGBA8, 1, pixels.data());
    const auto back = t.read();
    ASSERT_EQ(back.size(), pixels.size());
    EXPECT_EQ(std::memcmp(back.data(), pixels.data(), pixels.size()), 0);

    std::vector<float> floats(4 * 4 * 2);
    for (std::size_t i = 0; i < floats.size(); ++i) {
        floats[i] = static_cast<float>(i) * 0.125f - 1.5f;
    }
    gl::Texture2D f({4, 4}, GL_RG32F, 1, floats.data());
    const auto fb = f.read();
    EXPECT_EQ(std::memcmp(fb.data(), floats.data(), floats.size() * 4), 0);
}

TEST_F(GlObjectsTest, MipChainAndArrayLayers) {
    gl::Texture2DArray a({32, 16}, 3, GL_RGBA8, gl::kFullMipChain);
    EXPECT_EQ(a.levels(), 6);
    EXPECT_EQ(a.levelSize(5), glm::ivec2(1, 1));
    EXPECT_EQ(a.layers(), 3);
    gl::TextureCube c(8, GL_RGBA16F);
    EXPECT_EQ(c.target(), static_cast<GLenum>(GL_TEXTURE_CUBE_MAP));
    EXPECT_EQ(c.read().size(), std::size_t(8 * 8 * 4 * 4 * 6));
}

TEST_F(GlObjectsTest, IncompleteFramebufferNamesItselfAndTheReason) {
    gl::Framebuffer fb = gl::Framebuffer::create("empty test target");
    try {
        fb.check();
        FAIL() << "a framebuffer without attachments passed the completeness check";
    } catch (const RuntimeError& e) {
        EXPECT_NE(std::string(e.what()).find("empty test target"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("MISSING_ATTACHMENT"), std::string::npos) << e.what();
    }
    gl::Framebuffer::bindDefault();
}

TEST_F(GlObjectsTest, CompleteFramebufferPassesAndRenders) {
    gl::Texture2D color({8, 8}, GL_RGBA8);
    gl::Renderbuffer depth({8, 8}, GL_DEPTH_COMPONENT24);
    gl::Framebuffer fb = gl::Framebuffer::create("test target");
    fb.attachColor(0, color);
    fb.attachDepth(depth);
    fb.setDrawBuffers(1);
    EXPECT_NO_THROW(fb.check());
    fb.bindWithViewport({8, 8});
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    gl::Framebuffer::bindDefault();
    const auto px = color.read();
    EXPECT_EQ(static_cast<int>(px[0]), 255);
    EXPECT_NEAR(static_cast<int>(px[1]), 128, 1);
    EXPECT_EQ(static_cast<int>(px[2]), 0);
}

const char* kVert = "layout(location = 0) in vec3 aPosition;\n"
                    "void main() { gl_Position = vec4(aPosition, 1.0); }\n";

gl::ProgramDesc testDesc() {
    gl::ProgramDesc d{"test", "t.vert", "t.frag"};
    d.addUniform("uColor");
    return d;
}

TEST_F(GlObjectsTest, CompileErrorsNameTheFileAndLine) {
    gl::MemoryShaderFiles files({{"t.vert", kVert},
                                 {"inc.glsl", "vec3 helper() { return vec3(1.0); }\n"
                                              "vec3 broken() { return undefinedThing; }\n"},
                                 {"t.frag", "out vec4 c;\n#include \"inc.glsl\"\n"
                                            "void main() { c = vec4(helper(), 1.0); }\n"}},
                                "test");
    try {
        gl::Program::build(testDesc(), files);
        FAIL() << "a broken shader compiled";
    } catch (const gl::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("inc.glsl:2"), std::string::npos) << e.what();
    }
}

TEST_F(GlObjectsTest, SamplerWithoutAUnitIsRejected) {
    gl::MemoryShaderFiles files({{"t.vert", kVert},
                                 {"t.frag", "uniform sampler2D uTex; out vec4 c;\n"
                                            "void main() { c = texture(uTex, vec2(0.5)); }\n"}},
                                "test");
    EXPECT_THROW(gl::Program::build(testDesc(), files), gl::ShaderError);
    gl::ProgramDesc d = testDesc();
    d.addSampler("uTex");
    EXPECT_NO_THROW(gl::Program::build(d, files));
}

TEST_F(GlObjectsTest, AUniformBlockNobodyClaimedIsRejected) {
    gl::MemoryShaderFiles files({{"t.vert", kVert},
                                 {"t.frag", "layout(std140) uniform Mystery { vec4 uX; };\n"
                                            "out vec4 c; void main() { c = uX; }\n"}},
                                "test");
    const gl::ProgramDesc d{"test", "t.vert", "t.frag"};
    try {
        gl::Program::build(d, files);
        FAIL() << "a program with an unclaimed block linked";
    } catch (const gl::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("'Mystery'"), std::string::npos) << e.what();
    }
    gl::BlockBindings blocks;
    blocks.claim("Other", "a test");
    const GLuint binding = blocks.claim("Mystery", "a test");
    const gl::Program p = gl::Program::build(d, files, blocks);
    const GLuint index = glGetUniformBlockIndex(p.id(), "Mystery");
    GLint bound = -1;
    glGetActiveUniformBlockiv(p.id(), index, GL_UNIFORM_BLOCK_BINDING, &bound);
    EXPECT_EQ(bound, static_cast<GLint>(binding));
}

/// Shader files a test can edit between reloads.
class EditableFiles : public gl::ShaderFiles {
public:
    std::map<std::string, std::string> files;
    std::optional<std::string> read(const std::string& path) const override {
        const auto it = files.find(path);
        return it == files.end() ? std::nullopt : std::optional<std::string>(it->second);
    }
    std::string describe() const override { return "editable test files"; }
};

TEST_F(GlObjectsTest, HotReloadKeepsTheLastGoodProgram) {
    auto files = std::make_shared<EditableFiles>();
    files->files = {{"t.vert", kVert},
                    {"t.frag", "out vec4 c; uniform vec4 uColor; void main() { c = uColor; }\n"}};
    gl::ShaderLibrary lib(files);
    const gl::Program& p = lib.get(testDesc());
    const GLuint goodId = p.id();
    ASSERT_NE(goodId, 0u);

    for (const char* bad : {"this is not GLSL", "", "#include \"missing.glsl\"\n"}) {
        files->files["t.frag"] = bad;
        const auto result = lib.reload();
        ASSERT_EQ(result.errors.size(), 1u) << "'" << bad << "' compiled";
        EXPECT_EQ(p.id(), goodId) << "the failed reload replaced the program";
        EXPECT_EQ(glIsProgram(goodId), GL_TRUE);
    }
    files->files.erase("t.frag");
    EXPECT_EQ(lib.reload().errors.size(), 1u); // deleted file
    EXPECT_EQ(p.id(), goodId);

    files->files["t.frag"] = "out vec4 c; uniform vec4 uColor; void main() { c = uColor * 0.5; }\n";
    const auto fixed = lib.reload();
    EXPECT_TRUE(fixed.errors.empty());
    EXPECT_EQ(fixed.rebuilt, 1);
    EXPECT_NE(p.id(), goodId) << "the fixed file was not rebuilt";
    EXPECT_NE(p.location(0), -1);
}

// The renderer's start-up batch: programs started side by side, finished together; a
// broken one is dropped and named, the good ones come out whole.
TEST_F(GlObjectsTest, ABatchFinishesItsProgramsAndNamesTheBrokenOne) {
    auto files = std::make_shared<EditableFiles>();
    files->files = {{"t.vert", kVert},
                    {"t.frag", "out vec4 c; uniform vec4 uColor; void main() { c = uColor; }\n"},
                    {"bad.frag", "out vec4 c; void main() { c = notDeclared; }\n"}};
    gl::ProgramDesc bad = testDesc();
    bad.name = "bad";
    bad.fragment = "bad.frag";
    gl::ShaderLibrary lib(files);

    lib.beginBatch();
    const gl::Program& good = lib.get(testDesc());
    EXPECT_FALSE(good.finished()) << "a batch's program was built at once";
    EXPECT_NO_THROW(lib.get(bad)) << "a batch's compile error was read before endBatch";
    EXPECT_EQ(lib.size(), 2u);
    try {
        lib.endBatch();
        FAIL() << "a broken program in the batch went unreported";
    } catch (const gl::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.frag:1"), std::string::npos) << e.what();
    }
    EXPECT_EQ(lib.size(), 1u) << "the broken program was kept";
    EXPECT_TRUE(good.finished());
    EXPECT_NE(good.location(0), -1);
    EXPECT_EQ(&lib.get(testDesc()), &good);
    EXPECT_THROW(lib.get(bad), gl::ShaderError) << "after the batch, get() builds at once";
}

// The bench's pacing: at most `limit` frames unfinished, so a frame's timer result is
// there `limit` frames later (and the timers' rings never fill).
TEST_F(GlObjectsTest, FramePacerKeepsItsLimitOfFramesOnTheGpu) {
    EXPECT_THROW(gl::FramePacer(0), UsageError);
    EXPECT_THROW(gl::FramePacer(gl::FramePacer::kMaxLimit + 1), UsageError);
    gl::Texture2D t({64, 64}, GL_RGBA8);
    gl::Framebuffer fb = gl::Framebuffer::create("pacer target");
    fb.attachColor(0, t);
    fb.setDrawBuffers(1);
    fb.bindWithViewport({64, 64});
    for (int limit = 1; limit <= gl::FramePacer::kMaxLimit; ++limit) {
        gl::FramePacer pacer(limit);
        gl::GpuTimer timer;
        int arrived = 0;
        for (int frame = 0; frame < 8; ++frame) {
            timer.begin();
            glClear(GL_COLOR_BUFFER_BIT);
            timer.end();
            pacer.frameSubmitted();
            EXPECT_LE(pacer.inFlight(), limit);
            arrived += timer.poll();
            // Every frame but the last `limit` has finished, so its result has come.
            EXPECT_GE(arrived, frame + 1 - limit) << "limit " << limit << ", frame " << frame;
        }
        timer.finish();
    }
    gl::Framebuffer::bindDefault();
}

TEST_F(GlObjectsTest, GpuTimerMeasuresWithoutWaiting) {
    gl::GpuTimer timer;
    timer.keepSamples(8);
    gl::Texture2D t({64, 64}, GL_RGBA8);
    gl::Framebuffer fb = gl::Framebuffer::create("timer target");
    fb.attachColor(0, t);
    fb.setDrawBuffers(1);
    fb.bindWithViewport({64, 64});
    for (int i = 0; i < 3; ++i) {
        timer.begin();
        glClear(GL_COLOR_BUFFER_BIT);
        timer.end();
        timer.poll();
    }
    timer.finish();
    const auto samples = timer.takeSamples();
    EXPECT_EQ(samples.size(), 3u);
    gl::Framebuffer::bindDefault();
}

TEST_F(GlObjectsTest, GpuTimerKeepsOnlyWhatItWasAskedToKeep) {
    // By default only the last result (the viewer's stats); with keepSamples(n) at most n,
    // the newest, so a timer nobody takes from does not grow.
    gl::GpuTimer last;
    gl::GpuTimer kept;
    kept.keepSamples(4);
    for (int i = 0; i < 9; ++i) {
        last.begin(); // GL_TIME_ELAPSED spans may not overlap: one after the other
        last.end();
        kept.begin();
        kept.end();
        last.finish();
        kept.finish();
    }
    EXPECT_TRUE(last.lastMs().has_value());
    EXPECT_TRUE(last.takeSamples().empty());
    // 9 results into room for 4: at the 5th and the 7th and the 9th the oldest 2 go.
    EXPECT_EQ(kept.takeSamples().size(), 3u);
    EXPECT_TRUE(kept.takeSamples().empty()) << "taken once";
    kept.begin();
    kept.end();
    kept.finish();
    EXPECT_EQ(kept.takeSamples().size(), 1u) << "kept again after a take";
}

TEST_F(GlObjectsTest, PartTimerRunsInsideAPassTimer) {
    // A part timer (time stamps) inside an open GL_TIME_ELAPSED query: both
    // give one result per span and the GL reports no error (the debug output
    // would fail the test).
    gl::GpuTimer pass;
    gl::GpuTimer part(gl::GpuTimer::Kind::Part);
    pass.keepSamples(8);
    part.keepSamples(8);
    gl::Texture2D t({256, 256}, GL_RGBA8);
    gl::Framebuffer fb = gl::Framebuffer::create("part timer target");
    fb.attachColor(0, t);
    fb.setDrawBuffers(1);
    fb.bindWithViewport({256, 256});
    for (int i = 0; i < 3; ++i) { // fewer spans than the ring holds: none is skipped
        pass.begin();
        glClear(GL_COLOR_BUFFER_BIT);
        part.begin();
        glClear(GL_COLOR_BUFFER_BIT);
        part.end();
        pass.end();
    }
    pass.finish();
    part.finish();
    const auto passMs = pass.takeSamples();
    const auto partMs = part.takeSamples();
    ASSERT_EQ(passMs.size(), 3u);
    ASSERT_EQ(partMs.size(), 3u);
    for (double ms : partMs) {
        EXPECT_GE(ms, 0.0);
        EXPECT_LT(ms, 1000.0) << "a stamp difference this large means the stamps were misread";
    }
    EXPECT_TRUE(part.lastMs().has_value());
    gl::Framebuffer::bindDefault();
}

} // namespace
} // namespace pfx::test
