#pragma once
// The events of a run as an inline SVG timeline: a time axis, one lane per source in the order
// the sources first speak, a mark per event that names it on hover and links to its table row.
#include <string>
#include <vector>

#include "neuroloop/io/report_html.hpp"

namespace neuroloop::io {

/// The <svg> element; `end_ms` is where the time axis ends (the run's simulated time). The
/// marks link to `#event-<row index>`.
std::string events_timeline_svg(const std::vector<event_row>& events, double end_ms);

}  // namespace neuroloop::io
