#pragma once
// Absolute figures (steps/s) hold only on the machine that measured them, so each machine keeps
// its own record, named by a fingerprint of what sets those figures: the CPU model, the number of
// hardware threads and the compiler that built the binary.
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace neuroloop::app {

struct machine_fingerprint {
    std::string cpu, compiler;
    unsigned cores = 0;
    /// 16 hex digits of a hash of the three: the record's file name
    std::string id() const;
    nlohmann::json to_json() const;
};

/// This process's machine: /proc/cpuinfo's model name, the hardware threads, the compiler.
machine_fingerprint this_machine();

/// DIR/<id>.json, holding {"fingerprint": …, "benchmarks": {name: {"steps_per_s", "spread"}}}.
std::filesystem::path machine_record_path(const std::filesystem::path& dir, const machine_fingerprint& m);

/// The record of `m` in `dir`, or nothing for a machine that has none yet.
std::optional<nlohmann::json> read_machine_record(const std::filesystem::path& dir, const machine_fingerprint& m);

}  // namespace neuroloop::app
