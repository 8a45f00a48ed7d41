#include "placement.hpp"

#include <cmath>

#include <fmt/format.h>

#include "neuroloop/core/rng.hpp"

namespace neuroloop::brain {

std::vector<std::array<double, 3>> place(const population_spec& p, std::uint64_t seed) {
    const auto& pl = p.placement;
    std::vector<std::array<double, 3>> pos(p.size, {pl.origin_um[0], pl.origin_um[1], pl.origin_um[2]});
    core::rng_stream rng(seed, "placement." + p.name);
    switch (pl.k) {
        case placement_spec::kind::none:
            break;
        case placement_spec::kind::grid: {
            const std::size_t nx = pl.shape[0], ny = pl.shape[1], nz = pl.shape[2];
            if (nx * ny * nz != p.size)
                throw core::input_error(pl.loc, fmt::format("grid {}×{}×{} holds {} neurons, population '{}' has {}", nx, ny, nz, nx * ny * nz, p.name, p.size),
                                        "shape whose product is the population size");
            for (std::size_t i = 0; i < p.size; ++i) {
                const std::size_t ix = i % nx, iy = (i / nx) % ny, iz = i / (nx * ny);
                pos[i][0] += static_cast<double>(ix) * pl.spacing_um[0];
                pos[i][1] += static_cast<double>(iy) * pl.spacing_um[1];
                pos[i][2] += static_cast<double>(iz) * pl.spacing_um[2];
            }
            break;
        }
        case placement_spec::kind::box:
            for (auto& x : pos)
                for (int k = 0; k < 3; ++k) x[static_cast<std::size_t>(k)] += rng.uniform() * pl.size_um[k];
            break;
        case placement_spec::kind::column:
            for (auto& x : pos) {
                // uniform over the disc: radius ∝ √u
                const double r = pl.radius_um * std::sqrt(rng.uniform()), phi = 6.283185307179586 * rng.uniform();
                x[0] += r * std::cos(phi);
                x[1] += r * std::sin(phi);
                x[2] += rng.uniform() * pl.height_um;
            }
            break;
    }
    return pos;
}

}  // namespace neuroloop::brain
