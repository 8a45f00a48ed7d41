#pragma once
// The spike raster of a whole trial, accumulated into a fixed grid of (time, neuron) bins as the
// trial runs, so memory does not grow with its length; rendered to PNG at the end.
#include <cstdint>
#include <string>
#include <vector>

namespace neuroloop::io {

struct raster_group {
    std::string name;
    std::size_t first = 0, size = 0;
};

class raster {
public:
    raster(std::vector<raster_group> groups, double duration_ms, int width = 1200, int height = 600);
    /// Adds a spike of global neuron `neuron` at t_ms.
    void add(double t_ms, std::size_t neuron);
    /// Renders spikes up to `end_ms` with a population-rate strip below, to PNG at `path`.
    void write_png(const std::string& path, double end_ms) const;

private:
    std::vector<raster_group> groups_;
    double duration_ms_;
    int width_, height_;
    std::size_t n_neurons_ = 0;
    std::vector<std::uint32_t> bins_;  ///< [column · height + row]: the spikes of one step share a column, so a few cache lines
    std::vector<std::uint64_t> per_column_;
};

}  // namespace neuroloop::io
