// run.nwb: the layout of NWB 2.7's core namespace written directly with HDF5 (README.md, "NWB and SONATA files").
// Every typed group and dataset carries neurodata_type, namespace and object_id, as an NWB
// reader (pynwb, MatNWB) looks them up; times are in seconds from the run's start.
#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "neuroloop/io/nwb_file.hpp"
#include "neuroloop/io/output_file.hpp"
#include "neuroloop/io/report_html.hpp"
#include "nwb_h5.hpp"
#include "nwb_run_files.hpp"

namespace neuroloop::io {

namespace {
using json = nlohmann::ordered_json;
constexpr const char* nwb_version = "2.7.0";

// the tables' building blocks are HDMF's types, the rest NWB's own
constexpr const char* core_ns = "core";
constexpr const char* hdmf_ns = "hdmf-common";

void typed(hid_t obj, const char* ns, const char* neurodata_type, const std::string& description = {}) {
    h5::attr(obj, "namespace", ns);
    h5::attr(obj, "neurodata_type", neurodata_type);
    h5::attr(obj, "object_id", h5::uuid());
    if (!description.empty()) h5::attr(obj, "description", description);
}

template <class T>
void column(hid_t table, const std::string& name, const std::vector<T>& v, const std::string& description) {
    h5::write(table, name, v);
    typed(h5::dataset(table, name).get(), hdmf_ns, "VectorData", description);
}

void ids(hid_t table, std::size_t n) {
    std::vector<std::int64_t> id(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
    h5::write(table, "id", id);
    typed(h5::dataset(table, "id").get(), hdmf_ns, "ElementIdentifiers");
}

std::vector<double> seconds(const std::vector<double>& t_ms) {
    std::vector<double> s(t_ms.size());
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = t_ms[i] / 1000;
    return s;
}

std::string iso8601(std::chrono::system_clock::time_point t) {
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(t.time_since_epoch()).count();
    const std::time_t secs = static_cast<std::time_t>(us / 1000000);
    std::tm tm{};
    gmtime_r(&secs, &tm);
    return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:06}+00:00", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min,
                       tm.tm_sec, us % 1000000);
}

std::string text_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string text(const json& j, const char* key) { return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : ""; }

// spikes as the Units table: a row per neuron of every population, spiking or not, its spike
// times ragged through spike_times_index (row i's times end at index[i])
void write_units(hid_t root, const std::vector<population_spikes>& pops, double resolution_s) {
    const auto units = h5::group(root, "units");
    std::vector<double> times;
    std::vector<std::uint64_t> index;
    std::vector<std::string> population;
    std::vector<std::int64_t> neuron;
    for (const auto& p : pops) {
        std::vector<std::vector<double>> by_neuron(p.size);
        for (std::size_t k = 0; k < p.t_ms.size(); ++k) by_neuron[p.neuron[k]].push_back(p.t_ms[k] / 1000);
        for (std::size_t n = 0; n < p.size; ++n) {
            times.insert(times.end(), by_neuron[n].begin(), by_neuron[n].end());
            index.push_back(times.size());
            population.push_back(p.name);
            neuron.push_back(static_cast<std::int64_t>(n));
        }
    }
    typed(units.get(), core_ns, "Units", "spikes.csv: every neuron of the brain, its spike times in seconds");
    h5::attr(units.get(), "colnames", std::vector<std::string>{"spike_times", "population", "neuron"});
    ids(units.get(), index.size());
    column(units.get(), "spike_times", times, "the spike times for each unit in seconds");
    h5::write(units.get(), "spike_times_index", index);
    const auto ix = h5::dataset(units.get(), "spike_times_index");
    typed(ix.get(), hdmf_ns, "VectorIndex", "Index for VectorData 'spike_times'");
    h5::attr_ref(ix.get(), "target", "/units/spike_times");
    // a spike time is a multiple of the brain's step
    h5::attr_f64(h5::dataset(units.get(), "spike_times").get(), "resolution", resolution_s);
    column(units.get(), "population", population, "the brain's population");
    column(units.get(), "neuron", neuron, "the neuron's index in its population, as in spikes.csv");
}

// each probe of traces.csv a TimeSeries, its values stored as recorded with NWB's unit and
// conversion to it
void write_acquisition(hid_t root, const std::vector<probe_trace>& traces) {
    const auto acq = h5::group(root, "acquisition");
    for (const auto& p : traces) {
        const auto ts = h5::group(acq.get(), p.probe);
        typed(ts.get(), core_ns, "TimeSeries", fmt::format("traces.csv probe {}", p.probe));
        h5::attr(ts.get(), "comments", "no comments");
        h5::write(ts.get(), "data", p.value);
        const auto data = h5::dataset(ts.get(), "data");
        const auto u = unit_of_probe(p.probe);
        h5::attr(data.get(), "unit", u.unit);
        h5::attr_f32(data.get(), "conversion", static_cast<float>(u.conversion));
        h5::attr_f32(data.get(), "offset", 0.0f);
        h5::attr_f32(data.get(), "resolution", -1.0f);
        h5::write(ts.get(), "timestamps", seconds(p.t_ms));
        const auto t = h5::dataset(ts.get(), "timestamps");
        h5::attr_i32(t.get(), "interval", 1);
        h5::attr(t.get(), "unit", "seconds");
    }
}

// events.csv as the TimeIntervals table intervals/events: an event is an instant, so
// start_time = stop_time
void write_events(hid_t root, const std::vector<event_row>& events) {
    const auto intervals = h5::group(root, "intervals");
    const auto table = h5::group(intervals.get(), "events");
    typed(table.get(), core_ns, "TimeIntervals", "events.csv: what happened in the trial, each at one instant");
    h5::attr(table.get(), "colnames", std::vector<std::string>{"start_time", "stop_time", "source", "event", "detail"});
    std::vector<double> t;
    std::vector<std::string> source, event, detail;
    for (const auto& e : events) {
        t.push_back(e.t_ms / 1000);
        source.push_back(e.source), event.push_back(e.event), detail.push_back(e.detail);
    }
    ids(table.get(), t.size());
    column(table.get(), "start_time", t, "the event's time in seconds");
    column(table.get(), "stop_time", t, "the event's time in seconds (an instant)");
    column(table.get(), "source", source, "what logged the event");
    column(table.get(), "event", event, "the event");
    column(table.get(), "detail", detail, "its detail");
}

// provenance: the scene's own text, the command line and revision, and every input's sha256
void write_general(hid_t root, const std::string& run_dir, const json& summary) {
    const auto general = h5::group(root, "general");
    std::string scene_text, scene_path, collection;
    for (const auto& in : summary.value("inputs", json::array())) {
        collection += fmt::format("{} {} sha256:{}\n", text(in, "role"), text(in, "path"), text(in, "sha256"));
        if (text(in, "role") == "scene" && in.contains("copy")) {
            scene_path = text(in, "path");
            scene_text = text_file(run_dir + "/" + text(in, "copy"));
        }
    }
    h5::write(general.get(), "source_script", scene_text);
    h5::attr(h5::dataset(general.get(), "source_script").get(), "file_name", scene_path);
    std::string command;
    for (const auto& w : summary.value("command_line", json::array())) {
        if (!command.empty()) command += ' ';
        command += w.get<std::string>();
    }
    h5::write(general.get(), "notes",
              fmt::format("neuroloop {} revision {}\ncommand: {}\nseed: {}\nstatus: {}\n", text(summary, "version"), text(summary, "revision"),
                          command, summary.value("seed", json()).dump(), text(summary, "status")));
    h5::write(general.get(), "data_collection", collection);
}
}  // namespace

void write_nwb(const export_inputs& in) {
    const auto run = read_run_directory(in.run_dir);
    const auto spikes = read_spikes(in.run_dir, in.populations);
    const auto traces = read_traces(in.run_dir);
    const json& s = run.summary;

    const auto now = std::chrono::system_clock::now();
    // summary.json has no start time: the run began its wall time before it was written
    const auto start = now - std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(s.value("wall_s", 0.0)));
    h5::file f(in.run_dir + "/run.nwb");
    const hid_t root = f.root();
    typed(root, core_ns, "NWBFile");
    h5::attr(root, "nwb_version", nwb_version);
    h5::write(root, "identifier", fmt::format("neuroloop-{}-seed{}-{}", text(s, "name"), s.value("seed", json()).dump(), h5::uuid()));
    h5::write(root, "session_description", fmt::format("NeuroLoop closed-loop trial {} ({})", text(s, "name"), text(s, "scenario")));
    h5::write(root, "session_start_time", iso8601(start));
    h5::write(root, "timestamps_reference_time", iso8601(start));
    h5::write(root, "file_create_date", std::vector<std::string>{iso8601(now)});
    for (const char* g : {"analysis", "processing"}) h5::group(root, g);
    {
        const auto stimulus = h5::group(root, "stimulus");
        h5::group(stimulus.get(), "presentation");
        h5::group(stimulus.get(), "templates");
    }
    write_general(root, in.run_dir, s);
    write_units(root, spikes, s.value("brain_dt_ms", 0.0) / 1000);
    write_acquisition(root, traces);
    write_events(root, run.events);
    f.publish();
}

}  // namespace neuroloop::io
