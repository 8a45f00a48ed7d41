#pragma once
// The sensing side of `neuroloop bench`: camera rendering at the robots' resolutions, the Gabor
// bank and the DVS emulator, each beside a bare reference measured in the same run; and each
// scene's cameras as the loop drives them, beside bare OSMesa drawing the same frames.
#include <string>
#include <vector>

namespace neuroloop::app {

struct sensing_figure {
    std::string name, unit;
    double value = 0;      ///< NeuroLoop's path
    double reference = 0;  ///< the bare reference; 0 where there is none
    std::string reference_name;
};

/// Runs each measurement for about `seconds` (median of `repeats`).
std::vector<sensing_figure> measure_sensing(double seconds, int repeats);

/// One scene's cameras over `simulated_s` of a still world: the camera rig's path (what the loop
/// calls) against the bare OpenGL work of the same frames, in the same order, on one context.
struct camera_figure {
    std::string scene;
    std::string cameras;     ///< e.g. "dvs 128x128@1000Hz, observer 640x480@25Hz"
    std::size_t frames = 0;  ///< rendered in one pass
    double path_s = 0;       ///< the renderer thread's seconds for the rig's frames: drawing and conversion (median of the repeats)
    double handed_s = 0;     ///< wall seconds from take() to the frames delivered, hand-overs included (median)
    double bare_s = 0;       ///< wall seconds of bare OSMesa drawing the same frames (median)
};

/// Builds each scene's world and cameras as a trial does, with the default observer where the
/// scene films one, and measures them.
std::vector<camera_figure> measure_cameras(const std::vector<std::string>& scenes, double simulated_s, int repeats);

}  // namespace neuroloop::app
