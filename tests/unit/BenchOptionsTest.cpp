// The bench's own options: --size takes a comma list of sizes (each checked as
// --size is everywhere, the bad one named), other commands keep one size, and
// --no-limits turns the limit reference off.

#include "cli/CliOptions.h"

#include <gtest/gtest.h>

namespace pfx::cli {
namespace {

Options ok(const std::vector<std::string>& args) {
    const auto r = parse(args);
    if (const auto* e = std::get_if<Exit>(&r)) {
        ADD_FAILURE() << "parse failed: " << e->text;
        return {};
    }
    return std::get<Options>(r);
}

std::string failure(const std::vector<std::string>& args) {
    const auto r = parse(args);
    if (const auto* e = std::get_if<Exit>(&r)) {
        EXPECT_EQ(e->code, 2);
        return e->text;
    }
    ADD_FAILURE() << "parse accepted bad arguments";
    return {};
}

TEST(BenchOptionsTest, SizeListKeepsItsOrder) {
    const Options o = ok({"bench", "--size", "800x600,1920x1080,3840x2160"});
    ASSERT_EQ(o.benchSizes.size(), 3u);
    EXPECT_EQ(o.benchSizes[0].width, 800);
    EXPECT_EQ(o.benchSizes[1].height, 1080);
    EXPECT_EQ(o.benchSizes[2].width, 3840);
    ASSERT_TRUE(o.size);
    EXPECT_EQ(o.size->width, 800);
}

TEST(BenchOptionsTest, OneSizeAndNoSize) {
    const Options one = ok({"bench", "--size", "64x48"});
    ASSERT_EQ(one.benchSizes.size(), 1u);
    EXPECT_EQ(one.benchSizes[0].height, 48);
    EXPECT_TRUE(ok({"bench"}).benchSizes.empty()); // the bench's default, 1920x1080
}

TEST(BenchOptionsTest, BadSizeInTheListIsNamed) {
    EXPECT_NE(failure({"bench", "--size", "64x48,0x0"}).find("'0x0'"), std::string::npos);
    EXPECT_NE(failure({"bench", "--size", "64x48,abc"}).find("'abc'"), std::string::npos);
    EXPECT_NE(failure({"bench", "--size", "64x48,"}).find("''"), std::string::npos);
    EXPECT_NE(failure({"bench", "--size", "64x48,100000x2"}).find("too large"), std::string::npos);
    EXPECT_NE(failure({"bench", "--size", "64x48,64x48"}).find("64x48 twice"), std::string::npos);
}

TEST(BenchOptionsTest, OtherCommandsTakeOneSize) {
    EXPECT_NE(failure({"render", "--size", "64x48,96x64", "-o", "x.png"}).find("'64x48,96x64'"),
              std::string::npos);
}

TEST(BenchOptionsTest, NoLimitsTurnsTheReferenceOff) {
    EXPECT_TRUE(ok({"bench"}).benchLimits);
    EXPECT_FALSE(ok({"bench", "--no-limits"}).benchLimits);
}

} // namespace
} // namespace pfx::cli
