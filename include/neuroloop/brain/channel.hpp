#pragma once
// Channels declared in brain files, compiled: each gate's x∞(v) and τ(v) are evaluated once from
// their expressions into tables over v, so a declared channel costs a table lookup per gate and
// step, not an expression evaluation.
#include <memory>
#include <string>
#include <vector>

#include "neuroloop/brain/brain_spec.hpp"

namespace neuroloop::brain {

struct channel_table {
    static constexpr double v_min = -150, v_max = 100, v_step = 0.005;  ///< [mV]
    static constexpr double ca_max = 100, ca_step = 0.001;              ///< [µM], from 0
    struct gate {
        std::string name;
        int power = 1;
        bool of_calcium = false;
        double x_min = v_min, x_step = v_step;
        std::vector<double> inf, tau_ms;  ///< at x_min + k · x_step
        /// x∞ and τ at x (v, or the calcium concentration), linearly interpolated; clamped to the table's ends.
        void at(double x, double& inf_out, double& tau_out) const;
    };
    std::string name;
    double e_rev_mV = 0;
    bool calcium = false;  ///< its current fills the calcium pool
    std::vector<gate> gates;
    bool calcium_gated() const {
        for (const auto& g : gates)
            if (g.of_calcium) return true;
        return false;
    }
};

/// Evaluates a channel's expressions into its table; throws input_error at the expression for
/// a syntax error, an unknown name, or a value that is not a finite, positive rate or time.
std::shared_ptr<const channel_table> compile_channel(const channel_spec& spec);

}  // namespace neuroloop::brain
