// parkfx_image_check FILE.png [--min-stddev X] [--size WxH] [--same-as OTHER.png]: prints an
// image's size, mean colour and luma standard deviation, and fails when the file is missing
// or unreadable, has another size than --size, or is (nearly) uniform. A blank or
// single-colour frame is the usual symptom of a broken render, so the smoke test uses this to
// check its screenshot. --same-as compares with another image within the golden images'
// tolerance (tests/gl/GlTestSupport.h): a mean absolute difference of at most 1.5 and at most
// 1 % of the pixels more than 24 apart in a channel (the Windows build's images beside the
// Linux build's).

#include "core/Error.h"
#include "core/Image.h"
#include "core/Params.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

namespace {

int usage(const std::string& problem) {
    std::cerr << "parkfx_image_check: " << problem << "\n"
              << "usage: parkfx_image_check FILE.png [--min-stddev X] [--size WxH] "
                 "[--same-as OTHER.png]\n";
    return 2;
}

/// 0 when `image` (from `file`) matches `otherFile` within the golden images' tolerance.
int compare(const std::string& file, const pfx::Image& image, const std::string& otherFile) {
    pfx::Image other;
    try {
        other = pfx::loadImage(otherFile, 3, "image");
    } catch (const std::exception& e) {
        std::cerr << "parkfx_image_check: FAIL: " << e.what() << "\n";
        return 1;
    }
    if (other.width != image.width || other.height != image.height) {
        std::cerr << "parkfx_image_check: FAIL: " << file << " and " << otherFile
                  << " differ in size\n";
        return 1;
    }
    double sum = 0.0;
    std::size_t apart = 0;
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        int widest = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const int d = std::abs(int(image.pixels[i * 3 + c]) - int(other.pixels[i * 3 + c]));
            sum += d;
            widest = std::max(widest, d);
        }
        apart += widest > 24 ? 1 : 0;
    }
    const double mean = sum / (3.0 * static_cast<double>(pixels));
    const double fraction = static_cast<double>(apart) / static_cast<double>(pixels);
    std::printf("%s vs %s: mean difference %.3f, %.3f %% of pixels more than 24 apart\n",
                file.c_str(), otherFile.c_str(), mean, 100.0 * fraction);
    if (mean > 1.5 || fraction > 0.01) {
        std::cerr << "parkfx_image_check: FAIL: " << file << " is not the same image as "
                  << otherFile << " (allowed: mean difference 1.5, 1 % of pixels)\n";
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    std::string file;
    double minStddev = 8.0;
    std::optional<pfx::Size2> size;
    std::string other;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            if ((arg == "--min-stddev" || arg == "--size" || arg == "--same-as") && i + 1 >= argc) {
                return usage(arg + " needs a value");
            }
            if (arg == "--min-stddev") {
                const std::string value = argv[++i];
                char* end = nullptr;
                minStddev = std::strtod(value.c_str(), &end);
                if (value.empty() || *end != '\0' || !std::isfinite(minStddev) || minStddev < 0.0) {
                    return usage("--min-stddev '" + value + "' is not a number >= 0");
                }
            } else if (arg == "--same-as") {
                other = argv[++i];
            } else if (arg == "--size") {
                size = pfx::parseSize(argv[++i], "--size");
            } else if (!arg.empty() && arg[0] == '-') {
                return usage("unknown option '" + arg + "'");
            } else if (file.empty()) {
                file = arg;
            } else {
                return usage("more than one file given");
            }
        }
    } catch (const pfx::UsageError& e) {
        return usage(e.what());
    }
    if (file.empty()) {
        return usage("no image file given");
    }

    pfx::Image image;
    try {
        image = pfx::loadImage(file, 3, "image");
    } catch (const std::exception& e) {
        std::cerr << "parkfx_image_check: FAIL: " << e.what() << "\n";
        return 1;
    }
    const double pixels = static_cast<double>(image.width) * image.height;
    double sum[3] = {0.0, 0.0, 0.0};
    double lumaSum = 0.0;
    double lumaSquares = 0.0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            const double luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            for (int c = 0; c < 3; ++c) {
                sum[c] += p[c];
            }
            lumaSum += luma;
            lumaSquares += luma * luma;
        }
    }
    const double lumaMean = lumaSum / pixels;
    const double stddev = std::sqrt(std::max(0.0, lumaSquares / pixels - lumaMean * lumaMean));
    std::printf("%s: %dx%d, mean rgb %.1f %.1f %.1f, luma mean %.1f, luma stddev %.2f\n",
                file.c_str(), image.width, image.height, sum[0] / pixels, sum[1] / pixels,
                sum[2] / pixels, lumaMean, stddev);

    int result = 0;
    if (size && (image.width != size->width || image.height != size->height)) {
        std::cerr << "parkfx_image_check: FAIL: " << file << " is " << image.width << "x"
                  << image.height << ", expected " << size->width << "x" << size->height << "\n";
        result = 1;
    }
    if (stddev < minStddev) {
        std::fprintf(stderr,
                     "parkfx_image_check: FAIL: %s is (nearly) uniform: luma stddev %.2f is "
                     "below --min-stddev %.2f\n",
                     file.c_str(), stddev, minStddev);
        result = 1;
    }
    if (!other.empty() && compare(file, image, other) != 0) {
        result = 1;
    }
    return result;
}
