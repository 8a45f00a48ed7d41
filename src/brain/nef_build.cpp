// GCC 12 warns inside its own AVX-512 intrinsics when Eigen's dense solvers are built with
// -march=native (a known false positive of -Wmaybe-uninitialized); before any include, as
// the intrinsics arrive with the first Eigen header
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "nef_build.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "neuroloop/brain/brain_state.hpp"
#include "neuroloop/core/memory_budget.hpp"
#include "neuroloop/core/rng.hpp"
#include "neuroloop/core/suggest.hpp"
#include "neuroloop/brain/nef.hpp"
#include "connect.hpp"
#include "nef_function.hpp"

namespace neuroloop::brain {

using core::input_error;

namespace {

std::uint64_t ensemble_key(std::uint64_t seed, const std::string& name) { return core::stream_key(seed, "ensemble." + name); }

const nef::ensemble& require_ensemble(const expanded_spec& x, const std::string& name, const source_loc& loc) {
    if (auto it = x.ensembles.find(name); it != x.ensembles.end()) return *it->second;
    std::vector<std::string> names;
    for (const auto& [n, e] : x.ensembles) names.push_back(n);
    throw input_error(loc, fmt::format("no ensemble named '{}'{}", name, core::did_you_mean(name, names)),
                      names.empty() ? "an ensemble declared under `ensembles:`" : "one of " + core::one_of(names));
}

// M: post dimensions × decoded outputs
Eigen::MatrixXd dimension_map(const connection_spec& c, std::size_t outputs, std::size_t post_dims) {
    std::vector<std::size_t> dims = c.to_dims;
    if (dims.empty()) {
        if (outputs != post_dims)
            throw input_error(c.loc, fmt::format("connection '{}' decodes {} values into an ensemble of {} dimensions", c.name, outputs, post_dims),
                              "matching sizes, or `to_dims:` naming the dimensions it feeds");
        for (std::size_t d = 0; d < outputs; ++d) dims.push_back(d);
    }
    if (dims.size() != outputs)
        throw input_error(c.to_dims_loc, fmt::format("{} dimensions named for {} decoded values", dims.size(), outputs), "one dimension per decoded value");
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(post_dims), static_cast<Eigen::Index>(outputs));
    for (std::size_t k = 0; k < outputs; ++k) {
        if (dims[k] >= post_dims)
            throw input_error(c.to_dims_loc, fmt::format("dimension {} outside '{}' of {}", dims[k], c.post, post_dims),
                              fmt::format("indices below {}", post_dims));
        m(static_cast<Eigen::Index>(dims[k]), static_cast<Eigen::Index>(k)) = c.transform;
    }
    return m;
}

// what one spike adds to a first-order synapse's output for each unit of decoder (Nengo's
// zero-order-hold low-pass of spikes of height 1/dt)
double synapse_jump(double synapse_ms, double dt_ms) { return -std::expm1(-dt_ms / synapse_ms) / (dt_ms / 1000); }

// peak bytes of solving an ensemble's decoders: about 2n evaluation points × n rates, held twice
// (currents, then rates), and the n × n Gram matrix with its Cholesky factor, in doubles
double decoder_solve_bytes(std::size_t n) { return 48.0 * static_cast<double>(n) * static_cast<double>(n); }

// A decoder solve grows as n³: from a thousand or so neurons it takes seconds (8192 took a minute),
// so `check` and `run` say what they are solving before the wait, and how long it took after.
template <typename F>
auto reported_solve(std::size_t neurons, const std::string& what, F&& solve) {
    constexpr std::size_t reported_from = 1024;
    if (neurons < reported_from) return solve();
    fmt::print(stderr, "neuroloop: {}: solving for {} neurons (an n² system of {:.2g} GB)…\n", what, neurons, decoder_solve_bytes(neurons) / 1e9);
    const auto t0 = std::chrono::steady_clock::now();
    auto result = solve();
    fmt::print(stderr, "neuroloop: {}: solved in {:.1f} s\n", what, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return result;
}

}  // namespace

expanded_spec expand_ensembles(const brain_spec& spec, std::uint64_t seed, double& memory) {
    expanded_spec x{spec, {}};
    for (const auto& es : spec.ensembles) {
        double peak = memory;  // the decoder solve's matrices are freed once solved
        core::reserve_memory(peak, decoder_solve_bytes(es.neurons), es.loc,
                             fmt::format("ensemble '{}' of {} neurons (its decoder solve)", core::echo(es.name), es.neurons));
        const bool taken = x.ensembles.count(es.name) ||
                           std::any_of(spec.populations.begin(), spec.populations.end(), [&](const auto& p) { return p.name == es.name; });
        if (taken) throw input_error(es.loc, fmt::format("the name '{}' is taken", es.name), "ensemble names distinct from every population");
        try {
            x.ensembles[es.name] = reported_solve(es.neurons, fmt::format("ensemble '{}' (its decoders)", core::echo(es.name)),
                                                  [&] { return std::make_shared<const nef::ensemble>(nef::make_ensemble(es, ensemble_key(seed, es.name))); });
        } catch (const std::invalid_argument& e) {
            throw input_error(es.loc, e.what(), "max_rates_hz below 1000 / tau_ref_ms");
        }
        population_spec p;
        p.name = es.name;
        p.size = es.neurons;
        p.model = "nef_lif";
        p.loc = p.model_loc = es.loc;
        for (const auto& c : spec.connections)
            if (c.post == es.name) p.receptors.push_back({c.name, receptor_spec::shape::exponential, c.synapse_ms, 1, std::nullopt, "", c.loc});
        x.spec.populations.push_back(std::move(p));
    }
    for (const auto& c : spec.connections) {
        if (std::count_if(spec.connections.begin(), spec.connections.end(), [&](const auto& o) { return o.name == c.name; }) > 1)
            throw input_error(c.loc, fmt::format("connection '{}' is defined twice", c.name), "unique connection names (key `name:`)");
        const auto& pre = require_ensemble(x, c.pre, c.pre_loc);
        const auto& post = require_ensemble(x, c.post, c.post_loc);
        // the weight matrix, solved in doubles and kept in floats until connect() draws each pair
        // as a synapse: refused before the (long) decoder solve if that cannot be built
        const double pairs = static_cast<double>(pre.size()) * static_cast<double>(post.size());
        double peak = memory;
        core::reserve_memory(peak, (12 + bytes_per_synapse) * pairs, c.loc,
                             fmt::format("connection '{}' ({} × {} weights and synapses)", core::echo(c.name), pre.size(), post.size()));
        memory += 4 * pairs;
        const Eigen::MatrixXd d = reported_solve(pre.size(), fmt::format("connection '{}' (the decoders of its function)", core::echo(c.name)),
                                                 [&] { return function_decoders(c.function, pre, ensemble_key(seed, c.pre)); });
        const Eigen::MatrixXd map = dimension_map(c, static_cast<std::size_t>(d.cols()), post.dimensions);
        const Eigen::MatrixXd w = d * map.transpose() * post.scaled_encoders.transpose() * synapse_jump(c.synapse_ms, spec.dt_ms);
        projection_spec p;
        p.name = c.name;
        p.pre = c.pre;
        p.post = c.post;
        p.receptor = c.name;
        p.loc = c.loc;
        p.pre_loc = c.pre_loc;
        p.post_loc = c.post_loc;
        p.receptor_loc = c.loc;
        p.rule = connect_rule::all_to_all;
        p.weight_in_pA = true;
        p.weight.loc = c.loc;
        p.delay_ms.a = spec.dt_ms;
        p.delay_ms.loc = c.loc;
        p.weight_matrix.resize(static_cast<std::size_t>(w.size()));
        Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(p.weight_matrix.data(), w.rows(), w.cols()) = w.cast<float>();
        x.spec.projections.push_back(std::move(p));
    }
    return x;
}

void build_decoded(const brain_spec& spec, brain_model& m) {
    for (const auto& r : spec.record.decoded) {
        const int p = m.find_population(r.ensemble);
        if (p < 0 || !m.populations[static_cast<std::size_t>(p)].ensemble) {
            std::vector<std::string> names;
            for (const auto& pop : m.populations)
                if (pop.ensemble) names.push_back(pop.name);
            throw input_error(r.loc, fmt::format("no ensemble named '{}'{}", r.ensemble, core::did_you_mean(r.ensemble, names)),
                              names.empty() ? "an ensemble declared under `ensembles:`" : "one of " + core::one_of(names));
        }
        if (m.find_decoded(r.name) >= 0) throw input_error(r.loc, fmt::format("decoded readout '{}' is defined twice", r.name), "unique names");
        const auto& e = *m.populations[static_cast<std::size_t>(p)].ensemble;
        const Eigen::MatrixXd d = function_decoders(r.function, e, ensemble_key(m.seed, r.ensemble));
        decoded_readout out{r.name, static_cast<std::size_t>(p), static_cast<std::size_t>(d.cols()), {}, std::exp(-m.dt_ms / r.synapse_ms),
                            synapse_jump(r.synapse_ms, m.dt_ms)};
        out.decoders.resize(static_cast<std::size_t>(d.size()));
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.decoders.data(), d.rows(), d.cols()) = d;
        m.decoded.push_back(std::move(out));
    }
}

void update_decoded(const brain_model& m, brain_state& s, std::uint64_t first_step, std::uint64_t n_steps) {
    for (auto& part : s.partitions) part.decoded_cursor = 0;
    for (std::uint64_t step = first_step; step < first_step + n_steps; ++step) {
        for (auto& y : s.decoded)
            for (double& v : y) v *= m.decoded[static_cast<std::size_t>(&y - s.decoded.data())].decay;
        for (auto& part : s.partitions) {
            for (; part.decoded_cursor < part.n_log && part.log[part.decoded_cursor].step == step; ++part.decoded_cursor) {
                const std::size_t g = part.log[part.decoded_cursor].neuron;
                for (std::size_t r = 0; r < m.decoded.size(); ++r) {
                    const auto& d = m.decoded[r];
                    const auto& pop = m.populations[d.population];
                    if (g < pop.first || g >= pop.first + pop.size) continue;
                    const double* row = d.decoders.data() + (g - pop.first) * d.dimensions;
                    for (std::size_t j = 0; j < d.dimensions; ++j) s.decoded[r][j] += d.jump * row[j];
                }
            }
        }
    }
}

}  // namespace neuroloop::brain
