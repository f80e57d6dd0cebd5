#pragma once
/// A small seeded random generator (PCG32) whose sequence is the same on
/// every platform and compiler (std:: distributions are not), so the same
/// seed always builds the same park.

#include <cstdint>

namespace pfx {

class Rng {
public:
    explicit Rng(std::uint64_t seed, std::uint64_t stream = 0x9e3779b97f4a7c15ull)
        : m_inc((stream << 1u) | 1u) {
        next();
        m_state += seed;
        next();
    }

    std::uint32_t next() {
        const std::uint64_t old = m_state;
        m_state = old * 6364136223846793005ull + m_inc;
        const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }

    /// Uniform in [0, 1).
    float uniform() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); }
    /// Uniform in [lo, hi).
    float range(float lo, float hi) { return lo + (hi - lo) * uniform(); }
    /// Uniform integer in [lo, hi] (inclusive).
    int integer(int lo, int hi) {
        const auto span = static_cast<std::uint32_t>(hi - lo + 1);
        return lo + static_cast<int>(next() % span);
    }

private:
    std::uint64_t m_state = 0;
    std::uint64_t m_inc;
};

} // namespace pfx
