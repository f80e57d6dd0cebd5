// parkfx's texture cache (core/TextureCache.h, scene/CachedMaps.h): a miss makes and stores,
// a hit gives the maker's bytes without making them; an entry of another build, a corrupt
// file or one of the wrong shape is made again and stored over, never trusted; a folder
// that cannot be made is reported and the textures are still made.

#include "core/TextureCache.h"
#include "scene/CachedMaps.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <unistd.h>

namespace pfx {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kBuild = 0x1234;

std::string readAll(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

class TextureCacheTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("parkfx-texture-cache-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    TextureCache cache(std::uint64_t build = kBuild) const { return {m_dir, build}; }

    /// A surface through `c`, counting how often its maker ran.
    Image stone(TextureCache& c, int size = 32) {
        const std::vector<Image> images =
            c.get("stone " + std::to_string(size), {{size, size, 4}}, [&] {
                ++m_made;
                return std::vector<Image>{makeSurfaceTexture(Surface::Stone, size, 5u)};
            });
        return images.at(0);
    }

    fs::path m_dir;
    int m_made = 0;
};

TEST_F(TextureCacheTest, AMissMakesAndStoresAndAHitGivesTheSameBytesWithoutMaking) {
    const Image made = makeSurfaceTexture(Surface::Stone, 32, 5u);
    TextureCache first = cache();
    EXPECT_EQ(stone(first).pixels, made.pixels);
    EXPECT_EQ(m_made, 1);
    EXPECT_EQ(first.counts().missing, 1) << first.summary();
    EXPECT_EQ(first.counts().stored, 1) << first.summary();
    EXPECT_TRUE(fs::exists(first.fileOf("stone 32")));

    TextureCache second = cache();
    const Image loaded = stone(second);
    EXPECT_EQ(m_made, 1) << "a hit ran the maker";
    EXPECT_EQ(loaded.width, 32);
    EXPECT_EQ(loaded.channels, 4);
    EXPECT_EQ(loaded.pixels, made.pixels);
    EXPECT_EQ(second.summary(), "1 loaded, 0 made");
}

TEST_F(TextureCacheTest, EachMapIsTheMakersBytesFromAMissAndFromAHit) {
    for (int pass = 0; pass < 2; ++pass) {
        SCOPED_TRACE(pass == 0 ? "made and stored" : "loaded");
        TextureCache c = cache();
        EXPECT_EQ(cachedSurfaceTexture(&c, Surface::Bark, 64, 9u).pixels,
                  makeSurfaceTexture(Surface::Bark, 64, 9u).pixels);

        const TonalArtMap tam = cachedTonalArtMap(&c, 32, 11u);
        const TonalArtMap expected = makeTonalArtMap(32, 11u);
        EXPECT_EQ(tam.size, 32);
        ASSERT_EQ(tam.levels.size(), expected.levels.size());
        for (std::size_t l = 0; l < tam.levels.size(); ++l) {
            for (int t = 0; t < kHatchTones; ++t) {
                const Image& a = tam.levels[l][static_cast<std::size_t>(t)];
                const Image& b = expected.levels[l][static_cast<std::size_t>(t)];
                EXPECT_EQ(a.width, b.width);
                EXPECT_EQ(a.channels, 1);
                EXPECT_EQ(a.pixels, b.pixels) << "level " << l << " tone " << t;
            }
        }

        const ReliefMaps relief = cachedReliefMaps(&c, ReliefPattern::Tiles, 16, 7u);
        const ReliefMaps made = makeReliefMaps(ReliefPattern::Tiles, 16, 7u);
        EXPECT_EQ(relief.color.pixels, made.color.pixels);
        EXPECT_EQ(relief.relief.pixels, made.relief.pixels);

        EXPECT_EQ(c.counts().loaded, pass == 0 ? 0 : 3) << c.summary();
        EXPECT_EQ(c.counts().stored, pass == 0 ? 3 : 0) << c.summary();
    }
    // Another size or seed is another entry.
    TextureCache c = cache();
    EXPECT_EQ(cachedSurfaceTexture(&c, Surface::Bark, 64, 10u).pixels,
              makeSurfaceTexture(Surface::Bark, 64, 10u).pixels);
    EXPECT_EQ(cachedSurfaceTexture(&c, Surface::Bark, 32, 9u).width, 32);
    EXPECT_EQ(c.counts().missing, 2) << c.summary();
}

TEST_F(TextureCacheTest, AnEntryOfAnotherBuildIsMadeAgainAndStoredOver) {
    TextureCache old = cache(kBuild + 1);
    stone(old);
    TextureCache now = cache();
    EXPECT_EQ(stone(now).pixels, makeSurfaceTexture(Surface::Stone, 32, 5u).pixels);
    EXPECT_EQ(m_made, 2);
    EXPECT_EQ(now.counts().otherIdentity, 1) << now.summary();
    EXPECT_EQ(now.summary(), "0 loaded, 1 made (1 of another build)");
    EXPECT_EQ(now.counts().stored, 1);
    TextureCache again = cache();
    stone(again);
    EXPECT_EQ(again.counts().loaded, 1) << again.summary();
    EXPECT_EQ(m_made, 2);
}

TEST_F(TextureCacheTest, ACorruptFileIsMadeAgainNeverTrusted) {
    TextureCache first = cache();
    stone(first);
    const fs::path file = first.fileOf("stone 32");
    const std::string good = readAll(file);
    ASSERT_GT(good.size(), 32u * 32u * 4u);

    std::string flipped = good; // one pixel byte changed: the checksum fails
    flipped[flipped.size() - 100] = static_cast<char>(flipped[flipped.size() - 100] ^ 0x01);
    std::string lastByte = good; // the checksum's tail
    lastByte.back() = static_cast<char>(lastByte.back() ^ 0x80);
    const std::map<std::string, std::string> damaged = {
        {"empty", ""},
        {"cut in its header", good.substr(0, 20)},
        {"cut in its pixels", good.substr(0, good.size() - 9)},
        {"a pixel's byte flipped", flipped},
        {"the last byte flipped", lastByte},
        {"one byte too many", good + "x"},
        {"not a cache file", "P6\n4 4\n255\n" + std::string(48, '\x7f')},
    };
    for (const auto& [what, bytes] : damaged) {
        SCOPED_TRACE(what);
        writeAll(file, bytes);
        TextureCache c = cache();
        m_made = 0;
        EXPECT_EQ(stone(c).pixels, makeSurfaceTexture(Surface::Stone, 32, 5u).pixels);
        EXPECT_EQ(m_made, 1);
        EXPECT_EQ(c.counts().corrupt, 1) << c.summary();
        EXPECT_EQ(c.counts().loaded, 0);
        EXPECT_TRUE(readAll(file) == good) << "the entry was not written again";
    }
}

TEST_F(TextureCacheTest, AnEntryOfAnotherShapeIsRefusedAndMadeAgain) {
    // A whole, well-formed entry holding a 16 x 16 image under the key asked for at 32.
    TextureCache c = cache();
    c.get("stone 32", {{16, 16, 4}},
          [] { return std::vector<Image>{makeSurfaceTexture(Surface::Stone, 16, 5u)}; });
    TextureCache next = cache();
    const Image image = stone(next);
    EXPECT_EQ(image.width, 32);
    EXPECT_EQ(image.pixels, makeSurfaceTexture(Surface::Stone, 32, 5u).pixels);
    EXPECT_EQ(next.counts().refused, 1) << next.summary();
    EXPECT_EQ(next.counts().loaded, 0) << next.summary();
    EXPECT_NE(next.summary().find("1 of the wrong shape"), std::string::npos) << next.summary();
    TextureCache again = cache();
    EXPECT_EQ(stone(again).width, 32);
    EXPECT_EQ(again.counts().loaded, 1) << again.summary();
}

TEST_F(TextureCacheTest, AFolderThatCannotBeMadeIsReportedAndTheTexturesAreStillMade) {
    fs::create_directories(m_dir);
    writeAll(m_dir / "file", "not a folder");
    TextureCache c(m_dir / "file" / "textures", kBuild);
    EXPECT_EQ(stone(c).pixels, makeSurfaceTexture(Surface::Stone, 32, 5u).pixels);
    EXPECT_EQ(c.counts().storeFailed, 1);
    EXPECT_NE(c.problem().find((m_dir / "file" / "textures").string()), std::string::npos)
        << c.problem();
    EXPECT_NE(c.summary().find("1 not written"), std::string::npos) << c.summary();
}

TEST_F(TextureCacheTest, ABuildIsTheChecksumOfItsProgramsBytes) {
    fs::create_directories(m_dir);
    writeAll(m_dir / "a", std::string(1000, 'a'));
    writeAll(m_dir / "b", std::string(999, 'a') + "b");
    writeAll(m_dir / "c", std::string(1000, 'a'));
    EXPECT_NE(programBuild(m_dir / "a"), 0u);
    EXPECT_NE(programBuild(m_dir / "a"), programBuild(m_dir / "b"));
    EXPECT_EQ(programBuild(m_dir / "a"), programBuild(m_dir / "c"));
    EXPECT_EQ(programBuild(m_dir / "missing"), 0u);
}

TEST(Checksum, EveryByteCounts) {
    const std::string base(77, 'q'); // two 32-byte steps and a tail
    const std::uint64_t sum = checksum64(base);
    for (std::size_t i = 0; i < base.size(); ++i) {
        std::string changed = base;
        changed[i] = 'r';
        EXPECT_NE(checksum64(changed), sum) << "byte " << i;
    }
    EXPECT_NE(checksum64(base + '\0'), sum);
    EXPECT_NE(checksum64(""), checksum64(std::string(1, '\0')));
}

} // namespace
} // namespace pfx
