#pragma once
// The sound track is added to a finished video in a second pass rather than while the frames are
// encoded: a sound may start before the event that causes it (a negative offset) and a clip
// outlasts its event, so the track is only known when the trial ends; mixing it then and copying
// the already-encoded H.264 packets beside it costs a fraction of encoding them (measured in
// models/aibo/README.md, "Sounds") and leaves the encoder thread and the part file of a killed
// run as they were.
#include <string>

#include "neuroloop/io/audio.hpp"

namespace neuroloop::io {

/// Writes `out_path` (MP4): the video stream of `video_path`, its packets copied unchanged, and
/// `track` encoded as AAC beside it, cut or padded with silence to `length_s`. Returns why it
/// failed, or an empty string.
std::string add_sound_track(const std::string& video_path, const std::string& out_path, const pcm& track, double length_s);

}  // namespace neuroloop::io
