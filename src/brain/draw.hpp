#pragma once
#include "neuroloop/brain/brain_spec.hpp"
#include "neuroloop/core/rng.hpp"

namespace neuroloop::brain {

/// One value of `d` from `rng`.
inline double draw(const distribution& d, core::rng_stream& rng) {
    switch (d.k) {
        case distribution::kind::constant: return d.a;
        case distribution::kind::uniform: return rng.uniform(d.a, d.b);
        case distribution::kind::normal: return d.a + d.b * rng.normal();
    }
    return d.a;
}

/// Value number `index` of `d` in the stream `key`: counter-based, so whoever asks for it, in
/// whatever order, gets the same value.
inline double draw_at(const distribution& d, std::uint64_t key, std::uint64_t index) {
    switch (d.k) {
        case distribution::kind::constant: return d.a;
        case distribution::kind::uniform: return d.a + (d.b - d.a) * core::counter_uniform(key, index, 0);
        case distribution::kind::normal: return d.a + d.b * core::counter_normal(key, index);
    }
    return d.a;
}

}  // namespace neuroloop::brain
