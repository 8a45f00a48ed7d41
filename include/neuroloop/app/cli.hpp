#pragma once
// The `neuroloop` command line: run, check, bench, info.

namespace neuroloop::app {

/// Parses argv, runs the command and returns the process exit status.
int main(int argc, char** argv);

}  // namespace neuroloop::app
