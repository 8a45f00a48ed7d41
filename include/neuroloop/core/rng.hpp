#pragma once
// Random streams derived from (scenario seed, component name), never from the clock, and
// independent of how work is split among threads. Own algorithms rather than <random>'s
// distributions, whose output differs between standard libraries.
#include <cmath>
#include <cstdint>
#include <string_view>

namespace neuroloop::core {

/// SplitMix64 finaliser: a bijective 64-bit mix with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

/// Key of the stream named `name` under `seed` (FNV-1a of the name, mixed with the seed).
constexpr std::uint64_t stream_key(std::uint64_t seed, std::string_view name) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    return mix64(h ^ mix64(seed));
}

/// Uniform in [0, 1) as a pure function of (key, a, b): counter-based, so element a at step b
/// draws the same number whichever thread computes it.
inline double counter_uniform(std::uint64_t key, std::uint64_t a, std::uint64_t b) {
    const std::uint64_t x = mix64(key ^ mix64(a * 0xd1b54a32d192ed03ULL ^ mix64(b)));
    return static_cast<double>(x >> 11) * 0x1.0p-53;
}

/// Standard normal as a pure function of (key, a), by Box–Muller from two counter-based uniforms.
inline double counter_normal(std::uint64_t key, std::uint64_t a) {
    const double u1 = 1.0 - counter_uniform(key, a, 0);  // (0, 1]
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * counter_uniform(key, a, 1));
}

/// xoshiro256** sequential stream, for build-time work such as connectivity and initial values.
class rng_stream {
public:
    rng_stream(std::uint64_t seed, std::string_view name) {
        std::uint64_t k = stream_key(seed, name);
        for (auto& s : s_) s = k = mix64(k);
    }

    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Standard normal by Box–Muller (the second value is discarded to keep the stream stateless).
    double normal() {
        const double u1 = 1.0 - uniform();  // (0, 1]
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }
    /// Integer in [0, n).
    std::uint64_t below(std::uint64_t n) { return static_cast<std::uint64_t>(uniform() * static_cast<double>(n)); }

private:
    static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
};

}  // namespace neuroloop::core
