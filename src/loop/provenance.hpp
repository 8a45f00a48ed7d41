#pragma once
// What a run was made from, for summary.json: the command line, the version and git revision,
// and a sha256 of every file the scene reads; the scene and brain files are also copied into
// the run directory's inputs/, so a run can be repeated from its own directory.
#include <string>
#include <vector>

#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::loop {

/// The revision of the sources this binary was configured from (`git describe --always
/// --dirty`), or "unknown" outside a git checkout.
extern const char* const git_revision;

struct input_record {
    std::string role, path, sha256;
    std::string copy;  ///< relative to the run directory, or "" when not copied
};

struct provenance {
    std::vector<std::string> command_line;
    std::vector<input_record> inputs;
};

/// Every file `spec` reads, as (role, path): scene, brain, channel libraries, URDFs and their
/// meshes, motor files, images and video files given to cameras; each once, in that order.
std::vector<std::pair<std::string, std::string>> input_files(const scenario::scenario_spec& spec);

/// Hashes every input and copies the scene, brain and channel files into out_dir/inputs/.
/// Throws io::write_error, or core::input_error when an input cannot be read.
provenance record_provenance(const scenario::scenario_spec& spec, const std::vector<std::string>& command_line, const std::string& out_dir);

/// The sha256 of a file's content as 64 lowercase hex digits; throws core::input_error.
std::string sha256_of_file(const std::string& path);

}  // namespace neuroloop::loop
