#pragma once
/// The benchmark's limit reference, its arithmetic (no GL, unit-tested).
///
/// LimitReference measures, at a size, this GPU's texture-fetch rate per read
/// format (taps per ns) and fill rate per target format (pixels per ns). A
/// full-screen draw needs at least the longer of writing its pixels and making
/// its taps:
///   limit(draw) = max(pixels / fill(target), sum over formats f of taps_f * pixels / fetch(f))
/// and a pass needs at least the sum of its draws' limits. The bench sets each
/// pass's measured time against that: ratio = measured / limit (1 = as fast as
/// the reference passes; larger = time spent on something else, e.g. arithmetic).

#include "render/Effect.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pfx::limits {

/// Every TexelFormat, in the enum's order (the rates' index).
inline constexpr std::array kTexelFormats = {
    TexelFormat::Rgba8,         TexelFormat::Rgba16F,    TexelFormat::Rg16F,
    TexelFormat::Rg32F,         TexelFormat::R32F,       TexelFormat::R8,
    TexelFormat::Rgba16FLinear, TexelFormat::R32FLinear, TexelFormat::Depth};
inline constexpr std::size_t kTexelFormatCount = kTexelFormats.size();

constexpr std::size_t index(TexelFormat f) {
    return static_cast<std::size_t>(f);
}

static_assert(index(TexelFormat::Depth) + 1 == kTexelFormatCount,
              "kTexelFormats lists every TexelFormat, Depth last");

/// Whether `f` is a filtered read of another format.
constexpr bool filtered(TexelFormat f) {
    return f == TexelFormat::Rgba16FLinear || f == TexelFormat::R32FLinear;
}

/// The format the texels of `f` are stored in (itself unless filtered).
constexpr TexelFormat stored(TexelFormat f) {
    switch (f) {
    case TexelFormat::Rgba16FLinear:
        return TexelFormat::Rgba16F;
    case TexelFormat::R32FLinear:
        return TexelFormat::R32F;
    default:
        return f;
    }
}

/// The name the bench prints and writes as a JSON key.
constexpr std::string_view name(TexelFormat f) {
    switch (f) {
    case TexelFormat::Rgba8:
        return "RGBA8";
    case TexelFormat::Rgba16F:
        return "RGBA16F";
    case TexelFormat::Rg16F:
        return "RG16F";
    case TexelFormat::Rg32F:
        return "RG32F";
    case TexelFormat::R32F:
        return "R32F";
    case TexelFormat::R8:
        return "R8";
    case TexelFormat::Rgba16FLinear:
        return "RGBA16F_LINEAR";
    case TexelFormat::R32FLinear:
        return "R32F_LINEAR";
    case TexelFormat::Depth:
        return "DEPTH";
    }
    return "?";
}

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

/// A GPU's measured rates at one size; 0 = not measured.
struct Rates {
    std::array<double, kTexelFormatCount> fetchTapsPerNs{}; ///< per read format
    std::array<double, kTexelFormatCount> fillPxPerNs{};    ///< per stored format

    double fetch(TexelFormat f) const { return fetchTapsPerNs[index(f)]; }
    /// A filtered format's target is its stored format's.
    double fill(TexelFormat f) const { return fillPxPerNs[index(stored(f))]; }
};

/// `compute`'s rates where it has them, `raster`'s where not (a compute pass stores no
/// depth: a pass's compute limit keeps the raster fill of a depth target).
inline Rates merged(const Rates& compute, const Rates& raster) {
    Rates out = compute;
    for (std::size_t i = 0; i < kTexelFormatCount; ++i) {
        if (!(out.fetchTapsPerNs[i] > 0.0)) {
            out.fetchTapsPerNs[i] = raster.fetchTapsPerNs[i];
        }
        if (!(out.fillPxPerNs[i] > 0.0)) {
            out.fillPxPerNs[i] = raster.fillPxPerNs[i];
        }
    }
    return out;
}

/// Median of `v` (the mean of the middle two for an even count); NaN when empty.
inline double median(std::vector<double> v) {
    if (v.empty()) {
        return kUnknown;
    }
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    const double upper = v[mid];
    if (v.size() % 2 == 1) {
        return upper;
    }
    return 0.5 *
           (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

/// `count` per nanosecond done in `ms`; 0 (not measured) unless both are positive.
inline double perNs(double count, double ms) {
    return count > 0.0 && ms > 0.0 ? count / (ms * 1e6) : 0.0;
}

/// Least share of the fetch pass's time given to its taps: timer noise can make
/// the fetch pass no slower than the fill pass, and the rate must stay finite.
inline constexpr double kMinFetchShare = 0.1;

/// The fetch rate of `taps` made in a pass of `fetchMs` that also wrote its pixels,
/// which alone take `fillMs`: the fill time is taken out.
inline double fetchRate(double taps, double fetchMs, double fillMs) {
    const double fill = std::isfinite(fillMs) ? std::max(fillMs, 0.0) : 0.0;
    return perNs(taps, std::max(fetchMs - fill, kMinFetchShare * fetchMs));
}

/// Taps one fragment of `w` makes, over every format it reads.
inline double tapsPerPixel(const FullscreenWork& w) {
    double taps = 0.0;
    for (const auto& [format, n] : w.taps) {
        taps += n;
    }
    return taps;
}

/// Taps per fragment over several draws (weighted by their pixels); 0 without pixels.
inline double tapsPerPixel(const std::vector<FullscreenWork>& draws) {
    double taps = 0.0;
    double pixels = 0.0;
    for (const FullscreenWork& w : draws) {
        taps += tapsPerPixel(w) * w.pixels;
        pixels += w.pixels;
    }
    return pixels > 0.0 ? taps / pixels : 0.0;
}

/// The least time of one draw at `rates`, ms; NaN when a rate it needs is not measured.
inline double limitMs(const FullscreenWork& w, const Rates& rates) {
    if (w.pixels <= 0.0) {
        return 0.0;
    }
    const double fill = rates.fill(w.target);
    if (!(fill > 0.0)) {
        return kUnknown;
    }
    double fetchNs = 0.0;
    for (const auto& [format, taps] : w.taps) {
        if (taps <= 0.0) {
            continue;
        }
        const double fetch = rates.fetch(format);
        if (!(fetch > 0.0)) {
            return kUnknown;
        }
        fetchNs += taps * w.pixels / fetch;
    }
    return std::max(w.pixels / fill, fetchNs) * 1e-6;
}

/// The least time of a pass made of `draws`: the sum of theirs.
inline double limitMs(const std::vector<FullscreenWork>& draws, const Rates& rates) {
    double ms = 0.0;
    for (const FullscreenWork& w : draws) {
        ms += limitMs(w, rates);
    }
    return ms;
}

/// One full-screen pass set against the reference.
struct PassLimit {
    std::string name;
    double tapsPerPixel = 0.0; ///< per fragment, every format, over its draws
    double limitMs = kUnknown;
    double measuredMs = kUnknown; ///< median GPU time of the pass
    double ratio = kUnknown;      ///< measured / limit
    std::vector<FullscreenWork> draws;
};

/// The pass `name` of `draws` that took `measuredMs` (NaN: no timing), at `rates`.
inline PassLimit passLimit(std::string name, std::vector<FullscreenWork> draws, const Rates& rates,
                           double measuredMs) {
    PassLimit p;
    p.name = std::move(name);
    p.tapsPerPixel = tapsPerPixel(draws);
    p.limitMs = limitMs(draws, rates);
    p.measuredMs = measuredMs;
    p.ratio = p.limitMs > 0.0 && measuredMs >= 0.0 ? measuredMs / p.limitMs : kUnknown;
    p.draws = std::move(draws);
    return p;
}

} // namespace pfx::limits
