#include "nef_section.hpp"

#include <fmt/format.h>

namespace neuroloop::scenario {

using namespace neuroloop::brain;

namespace {

std::pair<double, double> read_range(const yaml_value& v, double lo, double hi) {
    const auto xs = v.items();
    if (xs.size() != 2) v.fail(fmt::format("{} numbers given", xs.size()), "[low, high]");
    const double a = xs[0].as_number(lo, hi), b = xs[1].as_number(lo, hi);
    if (a > b) v.fail("low end above high end", "[low, high] with low <= high");
    return {a, b};
}

std::vector<std::vector<double>> read_rows(const yaml_value& v) {
    std::vector<std::vector<double>> rows;
    for (const auto& row : v.items()) {
        rows.emplace_back();
        if (row.is_scalar()) rows.back().push_back(row.as_number());  // a 1-D sample may be a bare number
        else
            for (const auto& x : row.items()) rows.back().push_back(x.as_number());
    }
    return rows;
}

// `function: identity`, `function: [expr, …]` or `samples: {x: […], y: […]}`
nef_function_spec read_function(const yaml_value& v) {
    nef_function_spec f;
    f.loc = v.loc();
    if (auto samples = v.get("samples")) {
        if (v.has("function")) v.at("function").fail("both a function and samples given", "one of them");
        f.k = nef_function_spec::kind::samples;
        f.loc = samples->loc();
        f.sample_x = read_rows(samples->at("x"));
        f.sample_y = read_rows(samples->at("y"));
        samples->finish();
        return f;
    }
    const auto fn = v.get("function");
    if (!fn) return f;
    f.loc = fn->loc();
    if (fn->is_scalar()) {
        const std::string name = fn->as_string();
        if (name == "identity") return f;
        if (name == "square") f.expressions = {"x0 * x0"};
        else if (name == "product") f.expressions = {"x0 * x1"};
        else f.expressions = {name};  // one expression
    } else {
        for (const auto& e : fn->items()) f.expressions.push_back(e.as_string());
        if (f.expressions.empty()) fn->fail("no expressions", "one expression per decoded value");
    }
    f.k = nef_function_spec::kind::expressions;
    return f;
}

}  // namespace

ensemble_spec read_ensemble(const yaml_value& v) {
    ensemble_spec e;
    e.loc = v.loc();
    e.name = v.at("name").as_string();
    e.neurons = v.at("neurons").as_count(1, 1'000'000);
    e.dimensions = v.has("dimensions") ? v.at("dimensions").as_count(1, 64) : 1;
    e.radius = v.number("radius", 1, 1e-9);
    if (auto r = v.get("max_rates_hz")) std::tie(e.max_rate_lo_hz, e.max_rate_hi_hz) = read_range(*r, 1e-3, 1e6);
    if (auto r = v.get("intercepts")) std::tie(e.intercept_lo, e.intercept_hi) = read_range(*r, -1, 0.999);
    e.tau_rc_ms = v.number("tau_rc_ms", 20, 1e-3);
    e.tau_ref_ms = v.number("tau_ref_ms", 2, 0);
    v.finish();
    return e;
}

connection_spec read_connection(const yaml_value& v) {
    connection_spec c;
    c.loc = v.loc();
    const auto from = v.at("from"), to = v.at("to");
    c.pre = from.as_string();
    c.pre_loc = from.loc();
    c.post = to.as_string();
    c.post_loc = to.loc();
    c.name = v.string("name", c.pre + "->" + c.post);
    if (auto dims = v.get("to_dims")) {
        c.to_dims_loc = dims->loc();
        for (const auto& d : dims->items()) c.to_dims.push_back(d.as_count());
    }
    c.transform = v.number("transform", 1);
    c.synapse_ms = v.number("synapse_ms", 5, 1e-3);
    c.function = read_function(v);
    v.finish();
    return c;
}

decoded_spec read_decoded(const yaml_value& v) {
    decoded_spec d;
    d.loc = v.loc();
    d.ensemble = v.at("ensemble").as_string();
    d.name = v.string("name", d.ensemble);
    d.synapse_ms = v.number("synapse_ms", 5, 1e-3);
    d.function = read_function(v);
    v.finish();
    return d;
}

}  // namespace neuroloop::scenario
