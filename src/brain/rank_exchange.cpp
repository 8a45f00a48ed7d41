#include "neuroloop/brain/rank_exchange.hpp"

#include <algorithm>
#include <cstring>

#include "neuroloop/core/assert.hpp"
#include "neuroloop/core/interrupt.hpp"

namespace neuroloop::brain {

namespace {

constexpr std::size_t header = 5;  // doubles before a report's neurons

std::size_t owner(const brain_model& m, std::size_t g) {
    return static_cast<std::size_t>(std::upper_bound(m.rank_first.begin(), m.rank_first.end(), g) - m.rank_first.begin()) - 1;
}

// doubles of one mirrored neuron in a report: its state columns, then its receptors' conductances
std::size_t neuron_doubles(const brain_model& m, std::size_t g) {
    const auto& pop = m.populations[m.population_of(g)];
    return pop.model->state_names().size() + pop.receptors.size();
}

// the inputs rank 0 sets, in the order both sides walk them
template <class F>
void for_each_input(const brain_model& m, brain_state& s, const rank_exchange& x, F&& f) {
    for (std::size_t k = 0; k < m.stimuli.size(); ++k) {
        f(s.stimulus_probability[k].data(), s.stimulus_probability[k].size());
        f(s.stimulus_value[k].data(), s.stimulus_value[k].size());
    }
    for (const auto& [p, column] : x.written) f(s.populations[p].vars[column].data(), s.populations[p].vars[column].size());
}

}  // namespace

std::shared_ptr<rank_exchange> make_rank_exchange(const brain_model& m, const brain_state& s) {
    auto x = std::make_shared<rank_exchange>();
    x->comm = &core::ranks::world();
    NEUROLOOP_ASSERT(static_cast<std::size_t>(x->comm->size()) == m.n_ranks());
    const std::size_t n = m.n_ranks();
    for (std::size_t r = 0, k = 0; r < n; ++r) {
        x->partition_of_rank.push_back(k);
        k += r == static_cast<std::size_t>(m.rank) ? s.n_local : 1;
    }
    x->send.resize(m.rank_first[static_cast<std::size_t>(m.rank) + 1] - m.rank_first[static_cast<std::size_t>(m.rank)]);
    x->received.resize(m.n_neurons);
    x->block.resize(rank_exchange::spike_block + 1);
    x->blocks.resize(n * (rank_exchange::spike_block + 1));
    x->counts.resize(n);
    x->displs.resize(n);
    x->report_counts.resize(n);
    x->report_displs.resize(n);
    return x;
}

void share_access(const brain_model& m, brain_state& s, const state_access& access) {
    auto& x = *s.exchange;
    // rank 0's lists, as counts then flat numbers
    std::vector<std::uint64_t> flat;
    if (x.comm->rank() == 0) {
        for (const auto& [a, b] : access.read)
            for (std::size_t g = a; g < b; ++g) flat.push_back(g);
        std::sort(flat.begin(), flat.end());
        flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
        const std::size_t n_read = flat.size();
        for (const auto& [p, c] : access.written) flat.push_back(p), flat.push_back(c);
        flat.insert(flat.begin(), n_read);
    }
    std::uint64_t size = flat.size();
    x.comm->broadcast(&size, sizeof size);
    flat.resize(size);
    x.comm->broadcast(flat.data(), size * sizeof(std::uint64_t));
    const std::size_t n_read = flat[0];
    x.mirrored.assign(flat.begin() + 1, flat.begin() + 1 + static_cast<std::ptrdiff_t>(n_read));
    x.written.clear();
    for (std::size_t k = 1 + n_read; k + 1 < flat.size(); k += 2) x.written.emplace_back(flat[k], flat[k + 1]);

    std::size_t n_inputs = 1;
    for_each_input(m, s, x, [&](double*, std::size_t n) { n_inputs += n; });
    x.inputs.assign(n_inputs, 0.0);
    // a report: bad neuron, events, synapses, build time and a stop signal this rank received,
    // then the mirrored neurons this rank owns
    std::fill(x.report_counts.begin(), x.report_counts.end(), header);
    for (const auto g : x.mirrored) x.report_counts[owner(m, g)] += static_cast<std::int32_t>(neuron_doubles(m, g));
    std::int32_t at = 0;
    for (std::size_t r = 0; r < x.report_counts.size(); ++r) x.report_displs[r] = at, at += x.report_counts[r];
    x.report.resize(static_cast<std::size_t>(x.report_counts[static_cast<std::size_t>(m.rank)]));
    x.reports.resize(x.comm->rank() == 0 ? static_cast<std::size_t>(at) : 0);
}

void command_ranks(const brain_model& m, brain_state& s, std::uint64_t n_steps) {
    auto& x = *s.exchange;
    x.inputs[0] = static_cast<double>(n_steps);
    std::size_t at = 1;
    for_each_input(m, s, x, [&](double* v, std::size_t n) { std::copy(v, v + n, x.inputs.data() + at), at += n; });
    x.comm->broadcast(x.inputs.data(), x.inputs.size() * sizeof(double));
}

void stop_ranks(rank_exchange& x) {
    x.inputs[0] = 0;
    x.comm->broadcast(x.inputs.data(), x.inputs.size() * sizeof(double));
}

std::uint64_t next_command(const brain_model& m, brain_state& s) {
    auto& x = *s.exchange;
    x.comm->broadcast(x.inputs.data(), x.inputs.size() * sizeof(double));
    std::size_t at = 1;
    for_each_input(m, s, x, [&](double* v, std::size_t n) { std::copy(x.inputs.data() + at, x.inputs.data() + at + n, v), at += n; });
    return static_cast<std::uint64_t>(x.inputs[0]);
}

void report_to_first(const brain_model& m, brain_state& s) {
    auto& x = *s.exchange;
    const auto own = static_cast<std::size_t>(m.rank);
    std::int64_t bad = -1;
    std::uint64_t events = 0;
    for (std::size_t k = s.first_local; k < s.first_local + s.n_local; ++k) {
        if (bad < 0) bad = s.partitions[k].bad_neuron;
        events += s.partitions[k].events;
    }
    // counts below 2^53 travel exactly as doubles
    x.report[0] = static_cast<double>(bad);
    x.report[1] = static_cast<double>(events);
    x.report[2] = static_cast<double>(m.synapses.size());
    x.report[3] = m.build_s;
    x.report[4] = static_cast<double>(core::pending_signal().load(std::memory_order_relaxed));
    std::size_t at = header;
    const auto walk = [&](std::size_t rank, double* out, bool pack) {
        for (const auto g : x.mirrored) {
            if (owner(m, g) != rank) continue;
            const std::size_t p = m.population_of(g), i = g - m.populations[p].first, nr = m.populations[p].receptors.size();
            auto& ps = s.populations[p];
            for (auto& col : ps.vars) pack ? void(out[at++] = col[i]) : void(col[i] = out[at++]);
            for (std::size_t r = 0; r < nr; ++r) pack ? void(out[at++] = ps.g[i * nr + r]) : void(ps.g[i * nr + r] = out[at++]);
        }
    };
    walk(own, x.report.data(), true);
    x.comm->gather_to_first(x.report.data(), x.reports.data(), x.report_counts.data(), x.report_displs.data());
    if (own != 0) return;
    x.synapses_all = m.synapses.size();
    x.build_s_max = m.build_s;
    for (std::size_t r = 1; r < m.n_ranks(); ++r) {
        double* in = x.reports.data() + x.report_displs[r];
        auto& ghost = s.partitions[x.partition_of_rank[r]];
        ghost.bad_neuron = static_cast<std::int64_t>(in[0]);
        ghost.events = static_cast<std::uint64_t>(in[1]);
        x.synapses_all += static_cast<std::uint64_t>(in[2]);
        x.build_s_max = std::max(x.build_s_max, in[3]);
        // a SIGINT or SIGTERM that reached another rank stops the run as if it had reached this
        // one: rank 0 ends the loop, flushes and writes summary.json, and tells the others to stop
        int none = 0;
        if (const int sig = static_cast<int>(in[4]); sig != 0) core::pending_signal().compare_exchange_strong(none, sig);
        at = header;
        walk(r, in, false);
    }
}

void exchange_spikes(brain_state& s, std::uint64_t step) {
    auto& x = *s.exchange;
    const int parity = static_cast<int>(step & 1);
    std::int32_t n = 0;
    for (std::size_t k = s.first_local; k < s.first_local + s.n_local; ++k) {
        const auto& part = s.partitions[k];
        std::memcpy(x.send.data() + n, part.fired[parity].data(), part.n_fired[parity] * sizeof(std::uint32_t));
        n += static_cast<std::int32_t>(part.n_fired[parity]);
    }
    // the count and the first ids in one block per rank; what does not fit follows, if any rank had more
    constexpr std::size_t b = rank_exchange::spike_block;
    const std::size_t first = std::min<std::size_t>(static_cast<std::size_t>(n), b);
    x.block[0] = static_cast<std::uint32_t>(n);
    std::copy(x.send.data(), x.send.data() + first, x.block.data() + 1);
    x.comm->all_gather(x.block.data(), x.blocks.data(), b + 1);
    bool overflow = false;
    for (std::size_t r = 0, at = 0; r < x.counts.size(); ++r) {
        const std::size_t count = x.blocks[r * (b + 1)];
        x.counts[r] = static_cast<std::int32_t>(count > b ? count - b : 0);
        x.displs[r] = static_cast<std::int32_t>(at);
        at += static_cast<std::size_t>(x.counts[r]);
        overflow |= count > b;
    }
    if (overflow) x.comm->all_gather(x.send.data() + first, x.received.data(), x.counts.data(), x.displs.data());
    const auto own = static_cast<std::size_t>(x.comm->rank());
    for (std::size_t r = 0; r < x.counts.size(); ++r) {
        if (r == own) continue;
        auto& ghost = s.partitions[x.partition_of_rank[r]];
        const std::uint32_t* head = x.blocks.data() + r * (b + 1);
        const std::size_t count = head[0], in_block = std::min(count, b);
        std::uint32_t* out = ghost.fired[parity].data();
        std::copy(head + 1, head + 1 + in_block, out);
        std::copy(x.received.data() + x.displs[r], x.received.data() + x.displs[r] + (count - in_block), out + in_block);
        ghost.n_fired[parity] = count;
        for (std::size_t k = 0; k < count; ++k) ghost.log[ghost.n_log++] = {step, out[k]};
    }
}

}  // namespace neuroloop::brain
