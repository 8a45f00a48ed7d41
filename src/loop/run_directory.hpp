#pragma once
// The run directory is made for one run: a directory that already holds something is refused,
// so an earlier run's video or figure never sits beside new files as if they belonged together.
#include <string>

namespace neuroloop::loop {

/// Creates `dir` or accepts it empty. With `overwrite`, first deletes what an earlier run wrote
/// (the files of the run-directory contract, their .part files and inputs/), and refuses if
/// anything else is there. Throws core::input_error located at --out.
void prepare_run_directory(const std::string& dir, bool overwrite);

}  // namespace neuroloop::loop
