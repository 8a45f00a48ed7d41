// A cpg program: the chain CPG drives the units <prefix>1 … <prefix>N toward a gait of eq. 7.
// Its inputs scale the amplitude and frequency, add a lateral bias and pick one of its gaits;
// when they change, the CPG's targets change and its state converges smoothly (eqs. 2–4), so
// commands never jump, not even from slithering to rolling.
#include <algorithm>
#include <cmath>

#include "program_support.hpp"

namespace neuroloop::motor {

namespace {

gait_params preset(const program_spec& s, const gait_choice& c, int modules) {
    if (c.preset != "slithering" && c.preset != "rolling")
        throw core::input_error(c.loc, fmt::format("{}: unknown gait '{}'{}", s.name, c.preset, core::did_you_mean(c.preset, gait_presets())),
                                core::one_of(gait_presets()));
    gait_params g = c.preset == "slithering" ? slithering(modules) : rolling(modules);
    constexpr double deg = M_PI / 180;
    const std::pair<const char*, std::pair<double*, double>> fields[] = {
        {"amplitude_odd_deg", {&g.amplitude_odd_rad, deg}}, {"amplitude_even_deg", {&g.amplitude_even_rad, deg}},
        {"offset_odd_deg", {&g.offset_odd_rad, deg}},       {"offset_even_deg", {&g.offset_even_rad, deg}},
        {"cycles_odd", {&g.cycles_odd, 1}},                 {"cycles_even", {&g.cycles_even, 1}},
        {"w", {&g.w, 1}},                                   {"omega_odd_rad_s", {&g.omega_odd_rad_s, 1}},
        {"omega_even_rad_s", {&g.omega_even_rad_s, 1}},     {"y", {&g.y, 1}},
        {"z", {&g.z, 1}},                                   {"delta_deg", {&g.delta_rad, deg}},
    };
    for (const auto& [key, value] : c.settings) {
        bool known = false;
        for (const auto& [name, field] : fields)
            if (key == name) *field.first = value * field.second, known = true;
        if (!known) {
            std::vector<std::string> names;
            for (const auto& f : fields) names.emplace_back(f.first);
            throw core::input_error(c.settings_loc, fmt::format("{}: no gait parameter '{}'{}", s.name, key, core::did_you_mean(key, names)), core::one_of(names));
        }
    }
    if (s.head_first) g.omega_odd_rad_s = -g.omega_odd_rad_s, g.omega_even_rad_s = -g.omega_even_rad_s;
    return g;
}

std::vector<gait_params> presets(const program_spec& s, std::size_t modules) {
    std::vector<gait_params> out;
    for (const auto& c : s.gaits) out.push_back(preset(s, c, static_cast<int>(modules)));
    return out;
}

std::vector<std::string> units_of(const program_spec& s, const std::vector<std::string>& joints) {
    std::vector<std::string> units;
    for (int n = 1;; ++n) {
        const std::string name = s.joint_prefix + std::to_string(n);
        bool found = false;
        for (const auto& j : joints) found |= j == name;
        if (!found) break;
        units.push_back(name);
    }
    if (units.size() < 2)
        throw core::input_error(s.robot_loc, fmt::format("{}: robot '{}' has no joints {}1, {}2, …", s.name, s.robot, s.joint_prefix, s.joint_prefix),
                                "a robot whose chain joints are numbered from 1 (joint_prefix)");
    return units;
}

class cpg_program final : public program {
public:
    cpg_program(const program_spec& s, const std::vector<std::string>& joints, core::signal_bus& bus, core::signal_bus::component me)
        : choices_(s.gaits),
          units_(units_of(s, joints)),
          gaits_(presets(s, units_.size())),
          cpg_(units_.size(), s.a_per_s, s.mu_per_s),
          bases_(targets_of(gaits_)),
          base_(bases_[0]),
          now_(base_),
          commands_(command_channels(s, units_, bus, me)) {
        cpg_.set_targets(base_);
        cpg_.set_phases(gait_phases(gaits_[0]));
        const std::string base = fmt::format("motor.{}.", s.name);
        amplitude_ = bus.declare_input(base + "amplitude_scale", me, 1);
        bias_ = bus.declare_input(base + "bias_deg", me, 0);
        frequency_ = bus.declare_input(base + "frequency_scale", me, 1);
        gait_ = bus.declare_input(base + "gait", me, 0);
        script_ = std::make_unique<script_player>(s, bus, std::vector<std::string>{"amplitude_scale", "bias_deg", "frequency_scale", "gait"});
        for (const auto& e : s.script) {
            if (!e.play.empty()) throw core::input_error(e.loc, fmt::format("{}: a cpg program has no sequences to play", s.name), "set: {input: value}");
            for (const auto& [input, value] : e.set)
                if (input == "gait" && (value != std::floor(value) || value < 0 || value >= static_cast<double>(gaits_.size())))
                    throw core::input_error(e.loc, fmt::format("{}: no gait {}", s.name, value), fmt::format("an index 0 … {} into gaits", gaits_.size() - 1));
        }
    }

    void run(double t_s, core::signal_bus& bus, const event_sink& log) override {
        // what the script writes is read back one run later, when the bus has published it
        const bool scripted = script_wrote_;
        script_->run(t_s, bus);
        script_wrote_ = script_->wrote();
        const double amplitude = finite_input(bus, amplitude_, t_s, amplitude_now_);
        const double bias = finite_input(bus, bias_, t_s, bias_now_ * 180 / M_PI) * M_PI / 180;
        const double frequency = finite_input(bus, frequency_, t_s, frequency_now_);
        // a transfer function may write any number: the nearest gait there is
        const double gait_input = finite_input(bus, gait_, t_s, static_cast<double>(gait_now_));
        const auto gait = static_cast<std::size_t>(std::clamp(std::lround(gait_input), 0L, static_cast<long>(gaits_.size()) - 1));
        if (gait != gait_now_) {
            switch_to(bases_[gait], t_s);
            log("gait", fmt::format("{} ({})", choices_[gait].preset, gait));
        }
        if (amplitude != amplitude_now_ || bias != bias_now_ || frequency != frequency_now_ || gait != gait_now_) {
            retarget(amplitude, bias, frequency, gait != gait_now_);
            // the script's commands are events; a transfer function steering every step is a trace
            if (scripted) log("gait", fmt::format("amplitude x{} bias {:.1f} deg frequency x{}", amplitude, bias * 180 / M_PI, frequency));
            gait_now_ = gait;
        }
        cpg_.step(t_s - t_last_);
        t_last_ = t_s;
        const auto x = cpg_.outputs();
        for (std::size_t i = 0; i < units_.size(); ++i) bus.write(commands_[i], x[i]);
        if (const auto& scan = choices_[gait_now_].head_scan) bus.write(commands_[0], head_scan_angle(*scan, t_s, x));
    }

private:
    static std::vector<cpg_targets> targets_of(const std::vector<gait_params>& gaits) {
        std::vector<cpg_targets> out;
        for (const auto& g : gaits) out.push_back(gait_cpg_targets(g));
        return out;
    }

    // the gait's targets at t_s, copied into the buffers the program already has (no allocation)
    void switch_to(const cpg_targets& b, double t_s) {
        std::copy(b.amplitude_rad.begin(), b.amplitude_rad.end(), base_.amplitude_rad.begin());
        std::copy(b.bias_rad.begin(), b.bias_rad.end(), base_.bias_rad.begin());
        std::copy(b.frequency_rad_s.begin(), b.frequency_rad_s.end(), base_.frequency_rad_s.begin());
        std::copy(b.phase_lag_rate_rad_s.begin(), b.phase_lag_rate_rad_s.end(), base_.phase_lag_rate_rad_s.begin());
        for (std::size_t i = 0; i < b.phase_lag_rad.size(); ++i) base_.phase_lag_rad[i] = b.phase_lag_rad[i] + b.phase_lag_rate_rad_s[i] * t_s;
    }

    // unit i is module i + 1: even i are the odd, lateral modules, which the bias turns
    void retarget(double amplitude, double bias, double frequency, bool new_gait) {
        // a new gait brings its own phase lags, each taken as its representative (mod 2π) nearest
        // the chain's present lag: a whole turn to unwind would take the chain's slowest mode,
        // seconds, to undo; otherwise the lags stay as they have drifted so far
        for (std::size_t i = 0; new_gait && i + 1 < units_.size(); ++i) {
            const double actual = cpg_.phase(i + 1) - cpg_.phase(i);
            base_.phase_lag_rad[i] += 2 * M_PI * std::round((actual - base_.phase_lag_rad[i]) / (2 * M_PI));
        }
        const auto& lags = new_gait ? base_.phase_lag_rad : cpg_.targets().phase_lag_rad;
        for (std::size_t i = 0; i < units_.size(); ++i) {
            now_.amplitude_rad[i] = base_.amplitude_rad[i] * amplitude;
            now_.bias_rad[i] = base_.bias_rad[i] + (i % 2 == 0 ? bias : 0);
            now_.frequency_rad_s[i] = base_.frequency_rad_s[i] * frequency;
        }
        for (std::size_t i = 0; i + 1 < units_.size(); ++i) {
            now_.phase_lag_rad[i] = lags[i];
            now_.phase_lag_rate_rad_s[i] = base_.phase_lag_rate_rad_s[i] * frequency;
        }
        cpg_.set_targets(now_);
        amplitude_now_ = amplitude, bias_now_ = bias, frequency_now_ = frequency;
    }

    std::vector<gait_choice> choices_;
    std::vector<std::string> units_;
    std::vector<gait_params> gaits_;
    chain_cpg cpg_;
    std::vector<cpg_targets> bases_;  ///< each gait's targets at t = 0
    cpg_targets base_, now_;
    std::vector<std::size_t> commands_;
    std::size_t amplitude_, bias_, frequency_, gait_;
    std::unique_ptr<script_player> script_;
    double amplitude_now_ = 1, bias_now_ = 0, frequency_now_ = 1, t_last_ = 0;
    std::size_t gait_now_ = 0;
    bool script_wrote_ = false;
};

}  // namespace

std::unique_ptr<program> make_cpg_program(const program_spec& s, const std::vector<std::string>& joints, core::signal_bus& bus,
                                       core::signal_bus::component me) {
    return std::make_unique<cpg_program>(s, joints, bus, me);
}

std::vector<std::string> gait_presets() { return {"slithering", "rolling"}; }

}  // namespace neuroloop::motor
