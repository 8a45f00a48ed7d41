// brains/<name>.yaml → brain::brain_spec. The format is documented in brains/README.md.

#include <fmt/format.h>

#include "neuroloop/scenario/scenario.hpp"
#include "neuroloop/core/suggest.hpp"
#include "nef_section.hpp"
#include "sections.hpp"
#include "yaml_value.hpp"

namespace neuroloop::scenario {

using namespace neuroloop::brain;

namespace {

// a number, {uniform: [lo, hi]} or {normal: [mean, sd]}
distribution read_distribution(const yaml_value& v, double lo = -1e300, double hi = 1e300) {
    distribution d;
    d.loc = v.loc();
    if (v.is_scalar()) {
        d.a = v.as_number(lo, hi);
        return d;
    }
    if (!v.is_map()) v.fail("not a value or distribution", "a number, {uniform: [lo, hi]} or {normal: [mean, sd]}");
    const auto entries = v.entries();
    if (entries.size() != 1 || (entries[0].first != "uniform" && entries[0].first != "normal"))
        v.fail("not a distribution", "a number, {uniform: [lo, hi]} or {normal: [mean, sd]}");
    const auto args = entries[0].second.items();
    if (args.size() != 2) entries[0].second.fail(fmt::format("{} numbers given", args.size()), "a list of two numbers");
    d.a = args[0].as_number();
    d.b = args[1].as_number();
    if (entries[0].first == "uniform") {
        d.k = distribution::kind::uniform;
        if (!(d.a <= d.b)) entries[0].second.fail("low end above high end", "[lo, hi] with lo <= hi");
        if (d.a < lo || d.b > hi) entries[0].second.fail("range reaches outside the allowed values", fmt::format("bounds within [{}, {}]", lo, hi));
    } else {
        d.k = distribution::kind::normal;
        if (d.b < 0) args[1].fail("negative standard deviation", "sd >= 0");
    }
    return d;
}

void read_triple(const yaml_value& v, double* out, double lo) {
    const auto xs = v.as_triple(lo);
    std::copy(xs.begin(), xs.end(), out);
}

channel_spec read_channel(const yaml_value& v) {
    channel_spec c;
    c.loc = v.loc();
    c.name = v.at("name").as_string();
    c.e_rev_mV = v.at("e_rev_mV").as_number();
    c.calcium = v.has("calcium") && v.at("calcium").as_bool();
    for (const auto& g : v.at("gates").named_items("gate")) {
        gate_spec gs;
        gs.loc = g.loc();
        gs.name = g.at("name").as_string();
        gs.power = static_cast<int>(g.has("power") ? g.at("power").as_count(1, 8) : 1);
        if (auto of = g.get("of")) {
            const std::string x = of->as_string();
            if (x != "v" && x != "ca") of->fail(fmt::format("a gate of '{}'", x), "'v' (the default) or 'ca', the calcium concentration [uM]");
            gs.of_calcium = x == "ca";
        }
        const auto text = [&](const char* key, std::string& out, source_loc& loc) {
            if (auto e = g.get(key)) {
                out = e->as_string();
                loc = e->loc();
            }
        };
        text("alpha", gs.alpha, gs.alpha_loc);
        text("beta", gs.beta, gs.beta_loc);
        text("inf", gs.inf, gs.inf_loc);
        text("tau_ms", gs.tau_ms, gs.tau_loc);
        const bool rates = !gs.alpha.empty() && !gs.beta.empty(), steady = !gs.inf.empty() && !gs.tau_ms.empty();
        if (rates == steady) g.fail("a gate needs either alpha and beta, or inf and tau_ms", "{alpha: …, beta: …} or {inf: …, tau_ms: …}");
        g.finish();
        c.gates.push_back(gs);
    }
    v.finish();
    return c;
}

placement_spec read_placement(const yaml_value& v) {
    placement_spec p;
    p.loc = v.loc();
    const std::size_t k = v.at("kind").as_choice({"grid", "box", "column"}, "placement");
    if (k == 0) {
        p.k = placement_spec::kind::grid;
        const auto shape = v.at("shape").items();
        if (shape.size() != 3) v.at("shape").fail(fmt::format("{} numbers given", shape.size()), "[nx, ny, nz]");
        for (int i = 0; i < 3; ++i) p.shape[i] = shape[static_cast<std::size_t>(i)].as_count(1);
        if (auto s = v.get("spacing_um")) read_triple(*s, p.spacing_um, 0);
    } else if (k == 1) {
        p.k = placement_spec::kind::box;
        read_triple(v.at("size_um"), p.size_um, 0);
    } else {
        p.k = placement_spec::kind::column;
        p.radius_um = v.at("radius_um").as_number(0);
        p.height_um = v.at("height_um").as_number(0);
    }
    if (auto o = v.get("origin_um")) read_triple(*o, p.origin_um, -1e300);
    v.finish();
    return p;
}

population_spec read_population(const yaml_value& v) {
    population_spec p;
    p.loc = v.loc();
    p.name = v.at("name").as_string();
    p.size = v.at("size").as_count(1, 100'000'000);
    if (auto rate = v.get("mean_rate_hz")) p.mean_rate_hz = rate->as_number(0, 1e4);
    const auto model = v.at("model");
    p.model = model.as_string();
    p.model_loc = model.loc();
    if (auto integ = v.get("integrator")) {
        p.integrator = integ->as_string();
        p.integrator_loc = integ->loc();
    }
    if (auto params = v.get("params"))
        for (const auto& [key, value] : params->entries()) p.params[key] = {value.as_number(), value.loc()};
    if (auto receptors = v.get("receptors"))
        for (const auto& r : receptors->named_items("receptor")) {
            receptor_spec rs;
            rs.loc = r.loc();
            rs.name = r.at("name").as_string();
            rs.tau_ms = r.at("tau_ms").as_number(1e-6);
            if (auto e = r.get("e_rev_mV")) rs.e_rev_mV = e->as_number();
            rs.compartment = r.string("compartment", "");
            if (auto kind = r.get("kind")) {
                using shape = receptor_spec::shape;
                constexpr shape shapes[] = {shape::exponential, shape::alpha, shape::dual_exponential};
                rs.kind = shapes[kind->as_choice({"exponential", "alpha", "dual_exponential"}, "receptor kind")];
            }
            if (rs.kind == receptor_spec::shape::dual_exponential) rs.tau_rise_ms = r.at("tau_rise_ms").as_number(1e-6);
            r.finish();
            p.receptors.push_back(rs);
        }
    if (auto times = v.get("spike_times_ms")) {
        p.spike_times_loc = times->loc();
        for (const auto& neuron : times->items()) {
            p.spike_times_ms.emplace_back();
            for (const auto& t : neuron.items()) p.spike_times_ms.back().push_back(t.as_number(0));
        }
    }
    if (auto placement = v.get("placement")) p.placement = read_placement(*placement);
    if (auto channels = v.get("channels"))
        for (const auto& c : channels->items()) {
            channel_use u;
            u.loc = c.loc();
            u.name = c.at("name").as_string();
            u.g_mS_cm2 = c.at("g_mS_cm2").as_number(0);
            u.compartment = c.string("compartment", "");
            c.finish();
            p.channels.push_back(u);
        }
    if (auto compartments = v.get("compartments"))
        for (const auto& c : compartments->named_items("compartment")) {
            compartment_spec cs;
            cs.loc = c.loc();
            for (const auto& [key, value] : c.entries()) {
                if (key == "name") cs.name = value.as_string();
                else if (key == "parent") cs.parent = value.as_string(), cs.parent_loc = value.loc();
                else cs.params[key] = {value.as_number(), value.loc()};
            }
            if (cs.name.empty()) c.at("name");  // fails: a compartment needs a name
            p.compartments.push_back(cs);
        }
    if (auto init = v.get("init"))
        for (const auto& [key, value] : init->entries()) p.init[key] = read_distribution(value);
    v.finish();
    return p;
}

std::vector<std::pair<std::size_t, std::size_t>> read_pairs(const yaml_value& v) {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (const auto& pair : v.items()) {
        const auto ends = pair.items();
        if (ends.size() != 2) pair.fail(fmt::format("{} numbers given", ends.size()), "[pre, post]");
        pairs.emplace_back(ends[0].as_count(), ends[1].as_count());
    }
    return pairs;
}

// an explicit projection's pairs, each [pre, post] or, with its own weight and delay,
// [pre, post, weight, delay_ms] (PyNN's FromListConnector); all pairs alike
void read_explicit_pairs(const yaml_value& v, projection_spec& p) {
    const auto items = v.items();
    const std::size_t n = items.empty() ? 2 : items.front().items().size();
    for (const auto& pair : items) {
        const auto ends = pair.items();
        if (ends.size() != n || (n != 2 && n != 4))
            pair.fail(fmt::format("{} numbers given", ends.size()), n == 4 ? "[pre, post, weight, delay_ms] as the first pair" : "[pre, post] as the first pair, or [pre, post, weight, delay_ms]");
        p.pairs.emplace_back(ends[0].as_count(), ends[1].as_count());
        if (n == 4) {
            p.pair_weight.push_back(ends[2].as_number(p.weight_in_pA ? -1e12 : 0, 1e12));
            p.pair_delay_ms.push_back(ends[3].as_number(0, 1e7));
        }
    }
}

connect_rule read_rule(const yaml_value& v) {
    const std::string s = v.as_string();
    if (s == "all_to_all") return connect_rule::all_to_all;
    if (s == "one_to_one") return connect_rule::one_to_one;
    if (s == "fixed_probability") return connect_rule::fixed_probability;
    if (s == "fixed_indegree") return connect_rule::fixed_indegree;
    if (s == "fixed_total_number") return connect_rule::fixed_total_number;
    if (s == "distance_dependent") return connect_rule::distance_dependent;
    if (s == "explicit") return connect_rule::explicit_list;
    const std::vector<std::string> rules{"all_to_all", "one_to_one", "fixed_probability", "fixed_indegree", "fixed_total_number", "distance_dependent", "explicit"};
    v.fail(fmt::format("unknown rule '{}'{}", s, core::did_you_mean(s, rules)), core::one_of(rules));
}

projection_spec read_projection(const yaml_value& v, double dt_ms) {
    projection_spec p;
    p.loc = v.loc();
    const auto from = v.at("from"), to = v.at("to"), receptor = v.at("receptor");
    p.pre = from.as_string();
    p.pre_loc = from.loc();
    p.post = to.as_string();
    p.post_loc = to.loc();
    p.receptor = receptor.as_string();
    p.receptor_loc = receptor.loc();
    p.name = v.string("name", p.pre + "->" + p.post);
    p.rule = read_rule(v.at("rule"));
    if (p.rule == connect_rule::fixed_probability) p.probability = v.at("p").as_number(0, 1);
    if (p.rule == connect_rule::fixed_indegree) p.indegree = v.at("indegree").as_count(1);
    if (p.rule == connect_rule::fixed_total_number) {
        // a count, or the pairwise probability it stands for (NEST's microcircuit gives the latter)
        if (v.has("p") == v.has("n_synapses")) v.fail("fixed_total_number needs either n_synapses or p", "n_synapses: N or p: 0.1");
        if (auto n = v.get("n_synapses")) p.n_synapses = n->as_count(0);
        if (auto q = v.get("p")) p.probability = q->as_number(0, 0.999999);
    }
    if (p.rule == connect_rule::distance_dependent) {
        p.probability = v.at("p").as_number(0, 1);
        p.sigma_um = v.at("sigma_um").as_number(1e-9);
        const auto profile = v.get("profile");
        p.gaussian = !profile || profile->as_choice({"gaussian", "exponential"}, "profile") == 0;
        p.max_distance_um = v.number("max_distance_um", 1e300, 0);
    }
    p.allow_self = v.has("allow_self") ? v.at("allow_self").as_bool() : true;
    if (v.has("weight_pA") && !v.has("weight_nS")) {
        p.weight = read_distribution(v.at("weight_pA"));
        p.weight_in_pA = true;
    } else {
        p.weight = read_distribution(v.at("weight_nS"));
    }
    if (p.rule == connect_rule::explicit_list) read_explicit_pairs(v.at("pairs"), p);
    if (auto release = v.get("release_probability")) p.release_probability = release->as_number(0, 1);
    if (auto sv = v.get("stdp")) {
        stdp_spec s;
        s.loc = sv->loc();
        const auto rule = sv->get("rule");
        s.multiplicative = rule && rule->as_choice({"additive", "multiplicative"}, "STDP rule") == 1;
        s.a_plus = sv->number("a_plus", s.a_plus, 0, 1);
        s.a_minus = sv->number("a_minus", s.a_minus, 0, 1);
        s.tau_plus_ms = sv->number("tau_plus_ms", s.tau_plus_ms, 1e-6);
        s.tau_minus_ms = sv->number("tau_minus_ms", s.tau_minus_ms, 1e-6);
        if (auto rm = sv->get("reward_modulated")) s.reward_modulated = rm->as_bool();
        s.tau_elig_ms = sv->number("tau_elig_ms", s.tau_elig_ms, 1e-6);
        s.learning_rate = sv->number("learning_rate", s.learning_rate, 0);
        s.w_min = sv->number(p.weight_in_pA ? "w_min_pA" : "w_min_nS", 0);
        s.w_max = sv->at(p.weight_in_pA ? "w_max_pA" : "w_max_nS").as_number(s.w_min);
        sv->finish();
        p.stdp = s;
    }
    if (auto st = v.get("short_term")) {
        short_term_spec s;
        s.loc = st->loc();
        s.U = st->at("U").as_number(1e-9, 1);
        s.tau_rec_ms = st->number("tau_rec_ms", 0, 0);
        s.tau_facil_ms = st->number("tau_facil_ms", 0, 0);
        s.aug_delta = st->number("aug_delta", 0, 0);
        s.tau_aug_ms = st->number("tau_aug_ms", 0, 0);
        st->finish();
        p.short_term = s;
    }
    if (auto d = v.get("delay_ms")) {
        p.delay_ms = read_distribution(*d, 0);
    } else {
        p.delay_ms.a = dt_ms;
        p.delay_ms.loc = p.loc;
    }
    v.finish();
    return p;
}

stimulus_spec read_stimulus(const yaml_value& v, std::size_t index) {
    stimulus_spec s;
    s.loc = v.loc();
    const auto target = v.at("target");
    s.target = target.as_string();
    s.target_loc = target.loc();
    s.name = v.string("name", fmt::format("stimulus_{}", index));  // unnamed ones stay unique
    using kind = stimulus_spec::kind;
    constexpr kind kinds[] = {kind::step, kind::pulse_train, kind::probability_pulses, kind::value, kind::sine, kind::noise};
    s.k = kinds[v.at("kind").as_choice({"step", "pulse_train", "probability_pulses", "value", "sine", "noise"}, "stimulus kind")];
    if (auto first = v.get("first")) s.first = first->as_count();
    if (auto count = v.get("count")) s.count = count->as_count(1);
    if (s.k == stimulus_spec::kind::value) {
        if (auto value = v.get("value"))
            for (const auto& x : value->is_scalar() ? std::vector<yaml_value>{*value} : value->items()) s.value.push_back(x.as_number());
    } else if (s.k == stimulus_spec::kind::noise) {
        s.mean_nA = v.number("mean_nA", 0);
        s.stdev_nA = v.at("stdev_nA").as_number(0);
        s.interval_ms = v.at("interval_ms").as_number(1e-6);
    } else {
        s.amplitude_nA = v.at("amplitude_nA").as_number();
    }
    if (s.k == stimulus_spec::kind::sine) {
        s.offset_nA = v.number("offset_nA", 0);
        s.frequency_hz = v.at("frequency_hz").as_number(0);
        s.phase_deg = v.number("phase_deg", 0);
    }
    s.start_ms = v.number("start_ms", 0, 0);
    s.stop_ms = v.number("stop_ms", 1e300, s.start_ms);
    if (s.k == stimulus_spec::kind::pulse_train) {
        s.width_ms = v.at("width_ms").as_number(1e-6);
        s.period_ms = v.at("period_ms").as_number(s.width_ms);
    } else if (s.k == stimulus_spec::kind::probability_pulses) {
        s.width_ms = v.number("width_ms", 1, 1e-6);
        s.period_ms = v.number("period_ms", s.width_ms, s.width_ms);
        s.probability = v.number("probability", 0, 0, 1);
    }
    v.finish();
    return s;
}

record_spec read_record(const yaml_value& v) {
    record_spec r;
    r.loc = v.loc();
    if (auto spikes = v.get("spikes")) {
        if (!(spikes->is_scalar() && spikes->as_string() == "all"))
            for (const auto& s : spikes->items()) {
                r.spike_populations.push_back(s.as_string());
                r.spike_locs.push_back(s.loc());
            }
    }
    if (auto connections = v.get("connections")) r.connections = connections->as_bool();
    if (auto interval = v.get("trace_interval_ms")) {
        r.trace_interval_ms = interval->as_number(0.001);
        r.loc = interval->loc();
    }
    if (auto traces = v.get("traces"))
        for (const auto& t : traces->items()) {
            trace_spec ts;
            ts.loc = t.loc();
            if (t.has("projection")) {
                ts.projection = t.at("projection").as_string();
                ts.variable = t.string("variable", "weight");
                if (auto neurons = t.get("neurons"))
                    for (const auto& n : neurons->items()) ts.neurons.push_back(n.as_count());
                if (auto pairs = t.get("pairs")) ts.pairs = read_pairs(*pairs);
            } else {
                ts.population = t.at("population").as_string();
                ts.variable = t.string("variable", "v");
                for (const auto& n : t.at("neurons").items()) ts.neurons.push_back(n.as_count());
            }
            t.finish();
            r.traces.push_back(ts);
        }
    if (auto decoded = v.get("decoded"))
        for (const auto& d : decoded->items()) r.decoded.push_back(read_decoded(d));
    v.finish();
    return r;
}

}  // namespace

brain_spec read_brain_file(const std::string& file) { return read_brain(yaml_value::load_file(file, {file}, "brain file")); }

brain_spec read_brain(const yaml_value& root) {
    brain_spec b;
    const std::string& file = root.file();
    b.file = file;
    const auto dt = root.at("dt_ms");
    b.dt_ms = dt.as_number(0.001, 10);
    b.dt_loc = dt.loc();
    if (auto scale = root.get("scale")) {
        b.scale = scale->as_number(1e-4, 1);
        b.scale_loc = scale->loc();
    }
    // channel libraries first, relative to this file: a brain may then declare more of its own
    if (auto files = root.get("channel_files"))
        for (const auto& f : files->items()) {
            const auto library = yaml_value::load_file(f.as_input_file(file, "channel library", core::max_text_bytes), f.loc(), "channel library");
            b.channel_files.push_back(library.file());
            for (const auto& c : library.at("channels").named_items("channel")) b.channels.push_back(read_channel(c));
            library.finish();
        }
    if (auto channels = root.get("channels"))
        for (const auto& c : channels->named_items("channel")) b.channels.push_back(read_channel(c));
    if (auto ensembles = root.get("ensembles"))
        for (const auto& e : ensembles->named_items("ensemble")) b.ensembles.push_back(read_ensemble(e));
    if (auto populations = b.ensembles.empty() ? std::optional{root.at("populations")} : root.get("populations"))
        for (const auto& p : populations->named_items("population")) b.populations.push_back(read_population(p));
    if (auto connections = root.get("connections"))
        for (const auto& c : connections->items()) b.connections.push_back(read_connection(c));
    if (auto projections = root.get("projections"))
        for (const auto& p : projections->named_items("projection")) b.projections.push_back(read_projection(p, b.dt_ms));
    if (auto stimuli = root.get("stimuli"))
        for (const auto& s : stimuli->named_items("stimulus")) b.stimuli.push_back(read_stimulus(s, b.stimuli.size()));
    b.record.loc = root.loc();
    if (auto record = root.get("record")) b.record = read_record(*record);
    root.finish();
    return b;
}

}  // namespace neuroloop::scenario
