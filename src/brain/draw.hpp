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

}  // namespace neuroloop::brain
