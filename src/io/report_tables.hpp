#pragma once
// The tables of report.html: summary.json flattened, the events, and the provenance.
#include <string>

#include "neuroloop/io/report_html.hpp"

namespace neuroloop::io {

/// summary.json as rows of dotted keys (`component_s.brain`, `spikes.E`): the metrics, then the
/// status, times and real-time factor, then the rest;
/// the provenance keys are left to provenance_section. Each number shows readably, with its
/// exact value in the cell's title.
std::string summary_table(const nlohmann::ordered_json& summary);

/// One row per event, each with the id the timeline links to (`event-<index>`).
std::string events_table(const std::vector<event_row>& events);

/// The scene file, command line, version and revision, seed, and each input with its sha256 and
/// its copy under inputs/ (linked relatively; the scene's copy is also shown as text).
std::string provenance_section(const report_inputs& in);

}  // namespace neuroloop::io
