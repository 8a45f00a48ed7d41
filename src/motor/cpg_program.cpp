// A cpg program: the chain CPG drives the units <prefix>1 … <prefix>N toward a gait of eq. 7.
// Its inputs scale the amplitude and frequency and add a lateral bias; when they change, the
// CPG's targets change and its state converges smoothly (eqs. 2–4), so commands never jump.
#include <cmath>

#include "program_support.hpp"

namespace neuroloop::motor {

namespace {

gait_params preset(const program_spec& s, int modules) {
    if (s.gait != "slithering" && s.gait != "rolling")
        throw core::input_error(s.gait_loc, fmt::format("{}: unknown gait '{}'{}", s.name, s.gait, core::did_you_mean(s.gait, gait_presets())),
                                core::one_of(gait_presets()));
    gait_params g = s.gait == "slithering" ? slithering(modules) : rolling(modules);
    constexpr double deg = M_PI / 180;
    const std::pair<const char*, std::pair<double*, double>> fields[] = {
        {"amplitude_odd_deg", {&g.amplitude_odd_rad, deg}}, {"amplitude_even_deg", {&g.amplitude_even_rad, deg}},
        {"offset_odd_deg", {&g.offset_odd_rad, deg}},       {"offset_even_deg", {&g.offset_even_rad, deg}},
        {"cycles_odd", {&g.cycles_odd, 1}},                 {"cycles_even", {&g.cycles_even, 1}},
        {"w", {&g.w, 1}},                                   {"omega_odd_rad_s", {&g.omega_odd_rad_s, 1}},
        {"omega_even_rad_s", {&g.omega_even_rad_s, 1}},     {"y", {&g.y, 1}},
        {"z", {&g.z, 1}},                                   {"delta_deg", {&g.delta_rad, deg}},
    };
    for (const auto& [key, value] : s.gait_settings) {
        bool known = false;
        for (const auto& [name, field] : fields)
            if (key == name) *field.first = value * field.second, known = true;
        if (!known) {
            std::vector<std::string> names;
            for (const auto& f : fields) names.emplace_back(f.first);
            throw core::input_error(s.gait_settings_loc, fmt::format("{}: no gait parameter '{}'{}", s.name, key, core::did_you_mean(key, names)), core::one_of(names));
        }
    }
    if (s.head_first) g.omega_odd_rad_s = -g.omega_odd_rad_s, g.omega_even_rad_s = -g.omega_even_rad_s;
    return g;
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
    cpg_program(const program_spec& s, const std::vector<std::string>& joints, core::signal_bus& bus)
        : units_(units_of(s, joints)),
          gait_(preset(s, static_cast<int>(units_.size()))),
          cpg_(units_.size(), s.a_per_s, s.mu_per_s),
          base_(gait_cpg_targets(gait_)),
          now_(base_),
          head_scan_(s.head_scan),
          commands_(command_channels(s, units_, bus)) {
        cpg_.set_targets(base_);
        cpg_.set_phases(gait_phases(gait_));
        const std::string base = fmt::format("motor.{}.", s.name);
        amplitude_ = bus.declare(base + "amplitude_scale", 1);
        bias_ = bus.declare(base + "bias_deg", 0);
        frequency_ = bus.declare(base + "frequency_scale", 1);
        script_ = std::make_unique<script_player>(s, bus, std::vector<std::string>{"amplitude_scale", "bias_deg", "frequency_scale"});
        if (!s.script.empty())
            for (const auto& e : s.script)
                if (!e.play.empty()) throw core::input_error(e.loc, fmt::format("{}: a cpg program has no sequences to play", s.name), "set: {input: value}");
    }

    void run(double t_s, core::signal_bus& bus, const event_sink& log) override {
        // what the script writes is read back one run later, when the bus has published it
        const bool scripted = script_wrote_;
        script_->run(t_s, bus);
        script_wrote_ = script_->wrote();
        const double amplitude = bus.read(amplitude_), bias = bus.read(bias_) * M_PI / 180, frequency = bus.read(frequency_);
        if (amplitude != amplitude_now_ || bias != bias_now_ || frequency != frequency_now_) {
            retarget(amplitude, bias, frequency);
            // the script's commands are events; a transfer function steering every step is a trace
            if (scripted) log("gait", fmt::format("amplitude x{} bias {:.1f} deg frequency x{}", amplitude, bias * 180 / M_PI, frequency));
        }
        cpg_.step(t_s - t_last_);
        t_last_ = t_s;
        const auto x = cpg_.outputs();
        for (std::size_t i = 0; i < units_.size(); ++i) bus.write(commands_[i], x[i]);
        if (head_scan_) bus.write(commands_[0], head_scan_angle(*head_scan_, t_s, x));
    }

private:
    // unit i is module i + 1: even i are the odd, lateral modules, which the bias turns
    void retarget(double amplitude, double bias, double frequency) {
        const auto& lag = cpg_.targets().phase_lag_rad;  // the lags as they have drifted so far
        for (std::size_t i = 0; i < units_.size(); ++i) {
            now_.amplitude_rad[i] = base_.amplitude_rad[i] * amplitude;
            now_.bias_rad[i] = base_.bias_rad[i] + (i % 2 == 0 ? bias : 0);
            now_.frequency_rad_s[i] = base_.frequency_rad_s[i] * frequency;
        }
        for (std::size_t i = 0; i + 1 < units_.size(); ++i) {
            now_.phase_lag_rad[i] = lag[i];
            if (!base_.phase_lag_rate_rad_s.empty()) now_.phase_lag_rate_rad_s[i] = base_.phase_lag_rate_rad_s[i] * frequency;
        }
        cpg_.set_targets(now_);
        amplitude_now_ = amplitude, bias_now_ = bias, frequency_now_ = frequency;
    }

    std::vector<std::string> units_;
    gait_params gait_;
    chain_cpg cpg_;
    cpg_targets base_, now_;
    std::optional<head_scan_params> head_scan_;
    std::vector<std::size_t> commands_;
    std::size_t amplitude_, bias_, frequency_;
    std::unique_ptr<script_player> script_;
    double amplitude_now_ = 1, bias_now_ = 0, frequency_now_ = 1, t_last_ = 0;
    bool script_wrote_ = false;
};

}  // namespace

std::unique_ptr<program> make_cpg_program(const program_spec& s, const std::vector<std::string>& joints, core::signal_bus& bus) {
    return std::make_unique<cpg_program>(s, joints, bus);
}

std::vector<std::string> gait_presets() { return {"slithering", "rolling"}; }

}  // namespace neuroloop::motor
