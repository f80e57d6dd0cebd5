// Hot-reload faults, as the viewer meets them: the renderer reads its shaders from a
// directory, a shader of the lit scene is broken on disk (garbage, emptied, deleted, an
// include that does not exist), and the reload the viewer makes (F5 or on change) must keep
// rendering the same image with the last good programs and report an error naming the file;
// putting the file right must rebuild and render as before. A valid edit must show in the
// image (the reload really reads the directory).

#include "GlTestSupport.h"

#include "gl/ShaderSource.h"
#include "render/Embedded.h"
#include "render/Presets.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace pfx::test {
namespace {

namespace fs = std::filesystem;

constexpr glm::ivec2 kSize{64, 48};
const std::string kShader = "scene/phong.frag";

class HotReloadTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        dir = fs::temp_directory_path() / ("parkfx-reload-" + std::to_string(getpid()));
        fs::remove_all(dir);
        for (const auto& [path, text] : embeddedShaders()) {
            write(path, text);
        }
        files = std::make_shared<gl::DirectoryShaderFiles>(dir);
        renderer = std::make_unique<Renderer>(context(), files);
        renderer->params().set("scene.texture_size", "128");
        original = embeddedShaders().at(kShader);
    }
    void TearDown() override {
        renderer.reset();
        std::error_code ec;
        fs::remove_all(dir, ec);
        GlTest::TearDown();
    }

    void write(const std::string& path, const std::string& text) const {
        fs::create_directories((dir / path).parent_path());
        std::ofstream(dir / path, std::ios::binary) << text;
    }

    Image frame() { return renderImage(*renderer, kSize, *findPreset("park").camera); }

    /// The viewer's reload: every program rebuilt from the directory.
    gl::ShaderLibrary::ReloadResult reload() { return renderer->shaders().reload(files); }

    fs::path dir;
    std::shared_ptr<gl::DirectoryShaderFiles> files;
    std::unique_ptr<Renderer> renderer;
    std::string original;
};

/// True if some error names `text`.
bool named(const std::vector<std::string>& errors, const std::string& text) {
    for (const std::string& e : errors) {
        if (e.find(text) != std::string::npos) {
            return true;
        }
    }
    return false;
}

TEST_F(HotReloadTest, ABrokenShaderKeepsTheLastGoodProgramAndTheFixRecovers) {
    const Image good = frame();
    ASSERT_GT(lumaStdDev(good), 5.0) << saveForInspection(good, "reload-good");

    struct Fault {
        const char* what;
        std::string text; ///< the file's new content (unused when it is removed)
        bool remove;
        std::string named; ///< the error must name this
    };
    const std::vector<Fault> faults = {
        {"garbage", "this is not GLSL at all }{\n", false, kShader},
        {"an empty file", "", false, kShader},
        {"a deleted file", "", true, kShader},
        {"a missing include", "#include \"common/no-such-file.glsl\"\n" + original, false,
         "common/no-such-file.glsl"},
    };
    for (const Fault& f : faults) {
        SCOPED_TRACE(f.what);
        if (f.remove) {
            fs::remove(dir / kShader);
        } else {
            write(kShader, f.text);
        }
        const auto result = reload();
        EXPECT_FALSE(result.errors.empty()) << f.what << " compiled";
        EXPECT_TRUE(named(result.errors, f.named))
            << "no error names " << f.named << ": "
            << (result.errors.empty() ? std::string("none") : result.errors.front());
        EXPECT_EQ(renderer->shaders().lastErrors(), result.errors) << "what the viewer shows";
        const Image after = frame();
        EXPECT_EQ(differingFraction(after, good), 0.0)
            << "the image changed after " << f.what << "; "
            << saveForInspection(after, "reload-broken");
    }

    write(kShader, original);
    const auto fixed = reload();
    EXPECT_TRUE(fixed.errors.empty()) << fixed.errors.front();
    EXPECT_GT(fixed.rebuilt, 0);
    EXPECT_TRUE(renderer->shaders().lastErrors().empty());
    EXPECT_EQ(differingFraction(frame(), good), 0.0) << "the fixed shader renders differently";
}

TEST_F(HotReloadTest, AValidEditShowsInTheImage) {
    const Image good = frame();
    // Every lit pixel pure red: the image must change, and change back when undone.
    const auto main = original.rfind('}');
    ASSERT_NE(main, std::string::npos);
    std::string edited = original;
    edited.insert(main, "    fragColor = vec4(1.0, 0.0, 0.0, 1.0);\n");
    write(kShader, edited);
    const auto result = reload();
    ASSERT_TRUE(result.errors.empty()) << result.errors.front();
    const Image red = frame();
    EXPECT_GT(differingFraction(red, good, 24), 0.3) << saveForInspection(red, "reload-red");

    write(kShader, original);
    ASSERT_TRUE(reload().errors.empty());
    EXPECT_EQ(differingFraction(frame(), good), 0.0);
}

} // namespace
} // namespace pfx::test
