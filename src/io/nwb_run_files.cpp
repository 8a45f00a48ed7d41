#include "nwb_run_files.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>

#include "neuroloop/io/csv.hpp"
#include "neuroloop/io/output_file.hpp"

namespace neuroloop::io {

namespace {
// the whole file, or nothing when it does not exist: a run without probes has no traces.csv
std::string read_text(const std::string& path, bool required) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (required) throw write_error(fmt::format("cannot export the run: cannot read {}", path));
        return {};
    }
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// from_chars reads the shortest round-trip text the recorders print back to the same double
template <class T>
T number(const std::string& field, const std::string& path, std::size_t line) {
    T v{};
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (ec != std::errc{} || end != field.data() + field.size())
        throw write_error(fmt::format("{}:{}: '{}' is not a number (expected the run's own recording)", path, line, field));
    return v;
}

std::vector<std::vector<std::string>> rows_of(const std::string& path, bool required, std::size_t columns) {
    auto rows = parse_csv(read_text(path, required));
    for (std::size_t i = 1; i < rows.size(); ++i)
        if (rows[i].size() != columns)
            throw write_error(fmt::format("{}:{}: {} fields (expected {})", path, i + 1, rows[i].size(), columns));
    return rows;
}
}  // namespace

std::vector<population_spikes> read_spikes(const std::string& run_dir, const std::vector<population_size>& populations) {
    std::vector<population_spikes> out;
    std::unordered_map<std::string, std::size_t> index;
    for (const auto& p : populations) {
        index.emplace(p.name, out.size());
        out.push_back({p.name, p.size, {}, {}});
    }
    const std::string path = run_dir + "/spikes.csv";
    const auto rows = rows_of(path, true, 3);
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto it = index.find(rows[i][1]);
        if (it == index.end()) throw write_error(fmt::format("{}:{}: population '{}' is not in the brain", path, i + 1, rows[i][1]));
        auto& p = out[it->second];
        const auto n = number<std::uint64_t>(rows[i][2], path, i + 1);
        if (n >= p.size) throw write_error(fmt::format("{}:{}: neuron {} (expected < {}, the size of {})", path, i + 1, n, p.size, p.name));
        p.t_ms.push_back(number<double>(rows[i][0], path, i + 1));
        p.neuron.push_back(n);
    }
    return out;
}

std::vector<probe_trace> read_traces(const std::string& run_dir) {
    std::vector<probe_trace> out;
    std::unordered_map<std::string, std::size_t> index;
    const std::string path = run_dir + "/traces.csv";
    const auto rows = rows_of(path, false, 3);
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto [it, fresh] = index.emplace(rows[i][1], out.size());
        if (fresh) out.push_back({rows[i][1], {}, {}});
        auto& p = out[it->second];
        p.t_ms.push_back(number<double>(rows[i][0], path, i + 1));
        p.value.push_back(number<double>(rows[i][2], path, i + 1));
    }
    return out;
}

}  // namespace neuroloop::io
