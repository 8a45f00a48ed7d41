// gabor: seed 000's front end on a camera's frames: four orientations, frame differences,
// per-position spike probabilities.
#include <fmt/format.h>

#include "neuroloop/sense/gabor_bank.hpp"
#include "sensors.hpp"

namespace neuroloop::loop {

namespace {

class gabor final : public sensor {
public:
    explicit gabor(const sensor_args& a) : bank_(spec_of(a)) {
        first_ = sensor_output(a, "p0");
        for (std::size_t i = 1; i < bank_.probabilities().size(); ++i) sensor_output(a, fmt::format("p{}", i));
        for (const char* o : {"vertical", "horizontal", "diagonal_45", "diagonal_135"}) energy_.push_back(sensor_output(a, std::string("energy.") + o));
    }
    void read(core::tick, const cv::Mat& frame) override { bank_.process(frame); }
    void deliver(core::tick, const cv::Mat&, core::signal_bus& bus) override {
        const auto p = bank_.probabilities();
        for (std::size_t i = 0; i < p.size(); ++i) bus.write(first_ + i, p[i]);
        const auto e = bank_.channel_energy();
        for (std::size_t k = 0; k < e.size(); ++k) bus.write(energy_[k], e[k]);
    }

private:
    static sense::gabor_spec spec_of(const sensor_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        sense::gabor_spec g;
        g.sigma_px = r.number("sigma_px", g.sigma_px, 0.1, 100);
        g.lambda_px = r.number("lambda_px", g.lambda_px, 0.5, 1000);
        g.kernel_px = static_cast<int>(r.number("kernel_px", g.kernel_px, 3, 255));
        g.grid_cols = static_cast<int>(r.number("grid_cols", g.grid_cols, 1, 1024));
        g.grid_rows = static_cast<int>(r.number("grid_rows", g.grid_rows, 1, 1024));
        g.gain = r.number("gain", g.gain, 0, 1e6);
        g.loc = a.spec.loc;
        r.finish();
        return g;
    }
    sense::gabor_bank bank_;
    std::size_t first_;
    std::vector<std::size_t> energy_;
};

}  // namespace

std::unique_ptr<sensor> make_gabor(const sensor_args& a) { return std::make_unique<gabor>(a); }

}  // namespace neuroloop::loop
