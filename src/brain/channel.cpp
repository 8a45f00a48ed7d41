#include "neuroloop/brain/channel.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <muParser.h>

namespace neuroloop::brain {

void channel_table::gate::at(double x, double& inf_out, double& tau_out) const {
    const double pos = std::clamp((x - x_min) / x_step, 0.0, static_cast<double>(inf.size() - 1));
    const auto k = std::min(static_cast<std::size_t>(pos), inf.size() - 2);
    const double f = pos - static_cast<double>(k);
    inf_out = inf[k] + f * (inf[k + 1] - inf[k]);
    tau_out = tau_ms[k] + f * (tau_ms[k + 1] - tau_ms[k]);
}

namespace {

// an expression of v or of ca, checked once, then evaluated along the table
class expression {
public:
    expression(const std::string& text, const source_loc& loc, const std::string& what, bool of_calcium)
        : loc_(loc), what_(what), var_(of_calcium ? "ca" : "v"), unit_(of_calcium ? "uM" : "mV") {
        try {
            parser_.DefineVar(var_, &v_);
            parser_.SetExpr(text);
            parser_.Eval();
        } catch (const mu::Parser::exception_type& e) {
            throw core::input_error(loc, fmt::format("{}: {} at position {} of '{}'", what, e.GetMsg(), e.GetPos(), text),
                                    fmt::format("an expression of {} in muparser syntax", var_));
        }
    }
    double operator()(double v) {
        double y = at(v);
        // a removable singularity such as (v+55)/(1−e^{−(v+55)/10}) at −55 mV: take the limit
        if (!std::isfinite(y)) y = 0.5 * (at(v - 1e-6) + at(v + 1e-6));
        if (!std::isfinite(y))
            throw core::input_error(loc_, fmt::format("{} is {} at {} = {} {}", what_, y, var_, v, unit_),
                                    var_ == "v" ? "a finite value over −150 to 100 mV" : "a finite value over 0 to 100 uM");
        return y;
    }

private:
    double at(double v) {
        v_ = v;
        return parser_.Eval();
    }
    mu::Parser parser_;
    double v_ = 0;
    source_loc loc_;
    std::string what_, var_, unit_;
};

}  // namespace

std::shared_ptr<const channel_table> compile_channel(const channel_spec& spec) {
    auto t = std::make_shared<channel_table>();
    t->name = spec.name;
    t->e_rev_mV = spec.e_rev_mV;
    t->calcium = spec.calcium;
    for (const auto& g : spec.gates) {
        channel_table::gate out;
        out.name = g.name;
        out.power = g.power;
        out.of_calcium = g.of_calcium;
        out.x_min = g.of_calcium ? 0 : channel_table::v_min;
        out.x_step = g.of_calcium ? channel_table::ca_step : channel_table::v_step;
        const double x_max = g.of_calcium ? channel_table::ca_max : channel_table::v_max;
        const auto n = static_cast<std::size_t>(std::llround((x_max - out.x_min) / out.x_step)) + 1;
        const char* unit = g.of_calcium ? "uM" : "mV";
        const char* var = g.of_calcium ? "ca" : "v";
        out.inf.resize(n);
        out.tau_ms.resize(n);
        const bool rates = !g.alpha.empty();
        const std::string who = spec.name + "." + g.name;
        expression a(rates ? g.alpha : g.inf, rates ? g.alpha_loc : g.inf_loc, who + (rates ? " alpha" : " inf"), g.of_calcium);
        expression b(rates ? g.beta : g.tau_ms, rates ? g.beta_loc : g.tau_loc, who + (rates ? " beta" : " tau_ms"), g.of_calcium);
        for (std::size_t k = 0; k < n; ++k) {
            const double v = out.x_min + static_cast<double>(k) * out.x_step;
            const double x = a(v), y = b(v);
            if (rates) {
                if (x < 0 || y < 0 || x + y <= 0)
                    throw core::input_error(g.alpha_loc, fmt::format("{}: rates α = {}, β = {} at {} = {} {}", who, x, y, var, v, unit),
                                            "α, β >= 0 and not both 0");
                out.inf[k] = x / (x + y);
                out.tau_ms[k] = 1 / (x + y);
            } else {
                if (y <= 0) throw core::input_error(g.tau_loc, fmt::format("{}: tau_ms = {} at {} = {} {}", who, y, var, v, unit), "tau_ms > 0");
                out.inf[k] = x;
                out.tau_ms[k] = y;
            }
        }
        t->gates.push_back(std::move(out));
    }
    return t;
}

}  // namespace neuroloop::brain
