// decoded_readout (neuron→robot): one dimension of a decoded readout (brain file
// `record: decoded:`) as a signal offset + gain · value (seed 001's motor ensemble → head turn).
#include <fmt/format.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/suggest.hpp"
#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class decoded_readout final : public transfer_function {
public:
    explicit decoded_readout(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        const std::string name = r.text("decoded");
        const int k = a.brain.find_decoded(name);
        if (k < 0) {
            std::vector<std::string> names;
            for (const auto& d : a.brain.decoded) names.push_back(d.name);
            throw core::input_error(r.loc("decoded"), fmt::format("{}: no decoded readout named '{}'{}", a.spec.name, name, core::did_you_mean(name, names)),
                                    names.empty() ? "a readout under the brain file's `record: decoded:`" : "one of " + core::one_of(names));
        }
        readout_ = static_cast<std::size_t>(k);
        const auto& d = a.brain.decoded[readout_];
        dimension_ = static_cast<std::size_t>(r.number("dimension", 0, 0, static_cast<double>(d.dimensions) - 1));
        gain_ = r.number("gain", 1, -1e9, 1e9);
        offset_ = r.number("offset", 0, -1e9, 1e9);
        out_ = output_setting(a, r, fmt::format("brain.{}.{}", d.name, dimension_));
        r.finish();
    }
    void run(tf_context& c) override { c.signals.write(out_, offset_ + gain_ * c.state.decoded[readout_][dimension_]); }

private:
    std::size_t readout_, dimension_, out_;
    double gain_, offset_;
};

}  // namespace

std::unique_ptr<transfer_function> make_decoded_readout(const tf_args& a) { return std::make_unique<decoded_readout>(a); }

}  // namespace neuroloop::loop
