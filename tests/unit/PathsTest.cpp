// Paths from UTF-8 text (core/Paths.h): a folder and a file named with spaces and Polish
// letters are made, written and read back under the name given, on Linux and on Windows
// (under wine: there std::filesystem::path's plain conversion would mangle them).

#include "core/Paths.h"
#include "core/Image.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace pfx {
namespace {

TEST(Paths, Utf8TextRoundTrips) {
    const std::string text = "Zażółć gęślą/jaźń ÓŁ.png";
    EXPECT_EQ(utf8(pathFromUtf8(text)), text);
    EXPECT_EQ(utf8(pathFromUtf8(text).filename()), "jaźń ÓŁ.png");
    EXPECT_EQ(utf8(pathFromUtf8(text).extension()), ".png");
}

TEST(Paths, AFileUnderANonAsciiNameIsWrittenAndReadUnderThatName) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / pathFromUtf8("parkfx paths żółć");
    std::filesystem::remove_all(dir);
    const std::filesystem::path file = dir / pathFromUtf8("jaźń ÓŁ.png");
    ensureParentDirectory(file);
    Image img(3, 2, 4);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        img.pixels[i] = static_cast<std::uint8_t>(i * 10);
    }
    savePng(file, img);
    // The folder holds exactly one entry, under the name given.
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        names.push_back(utf8(entry.path().filename()));
    }
    EXPECT_EQ(names, std::vector<std::string>{"jaźń ÓŁ.png"});
    const Image back = loadImage(file, 4, "image");
    EXPECT_EQ(back.pixels, img.pixels);
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace pfx
