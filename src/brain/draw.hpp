#pragma once
#include "neuroloop/brain/brain_spec.hpp"
#include "neuroloop/core/rng.hpp"

namespace neuroloop::brain {

/// A value of `d` made from a uniform in [0, 1) and a standard normal, each asked for only if
/// `d`'s kind needs it.
template <class Uniform, class Normal>
double shaped(const distribution& d, Uniform uniform, Normal normal) {
    switch (d.k) {
        case distribution::kind::constant: return d.a;
        case distribution::kind::uniform: return d.a + (d.b - d.a) * uniform();
        case distribution::kind::normal: return d.a + d.b * normal();
    }
    return d.a;
}

/// One value of `d` from `rng`.
inline double draw(const distribution& d, core::rng_stream& rng) {
    return shaped(d, [&] { return rng.uniform(); }, [&] { return rng.normal(); });
}

/// Value number `index` of `d` in the stream `key`: counter-based, so whoever asks for it, in
/// whatever order, gets the same value.
inline double draw_at(const distribution& d, std::uint64_t key, std::uint64_t index) {
    return shaped(d, [&] { return core::counter_uniform(key, index, 0); }, [&] { return core::counter_normal(key, index); });
}

}  // namespace neuroloop::brain
