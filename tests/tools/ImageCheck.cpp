// parkfx_image_check FILE.png [--min-stddev X] [--size WxH]: prints an image's size, mean
// colour and luma standard deviation, and fails when the file is missing or unreadable, has
// another size than --size, or is (nearly) uniform. A blank or single-colour frame is the
// usual symptom of a broken render, so the smoke test uses this to check its screenshot.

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
              << "usage: parkfx_image_check FILE.png [--min-stddev X] [--size WxH]\n";
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    std::string file;
    double minStddev = 8.0;
    std::optional<pfx::Size2> size;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            if ((arg == "--min-stddev" || arg == "--size") && i + 1 >= argc) {
                return usage(arg + " needs a value");
            }
            if (arg == "--min-stddev") {
                const std::string value = argv[++i];
                char* end = nullptr;
                minStddev = std::strtod(value.c_str(), &end);
                if (value.empty() || *end != '\0' || !std::isfinite(minStddev) || minStddev < 0.0) {
                    return usage("--min-stddev '" + value + "' is not a number >= 0");
                }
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
    return result;
}
