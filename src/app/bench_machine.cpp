#include "bench_machine.hpp"

#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "neuroloop/core/error.hpp"

namespace neuroloop::app {

namespace fs = std::filesystem;

namespace {

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    // x86 names it "model name", many ARM kernels only "Hardware" or "CPU part"
    for (const char* key : {"model name", "Hardware", "CPU part"}) {
        in.clear();
        in.seekg(0);
        while (std::getline(in, line))
            if (line.rfind(key, 0) == 0 && line.find(':') != std::string::npos) {
                const auto v = line.substr(line.find(':') + 1);
                return v.substr(std::min(v.find_first_not_of(' '), v.size()));
            }
    }
    return "unknown";
}

}  // namespace

std::string machine_fingerprint::id() const {
    // FNV-1a: stable across builds and platforms, unlike std::hash
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : fmt::format("{}|{}|{}", cpu, cores, compiler)) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    return fmt::format("{:016x}", h);
}

nlohmann::json machine_fingerprint::to_json() const { return {{"cpu", cpu}, {"cores", cores}, {"compiler", compiler}, {"id", id()}}; }

machine_fingerprint this_machine() {
#if defined(__clang__)
    const std::string compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
    const std::string compiler = "gcc " __VERSION__;
#else
    const std::string compiler = "unknown";
#endif
    return {cpu_model(), compiler, std::thread::hardware_concurrency()};
}

fs::path machine_record_path(const fs::path& dir, const machine_fingerprint& m) { return dir / (m.id() + ".json"); }

std::optional<nlohmann::json> read_machine_record(const fs::path& dir, const machine_fingerprint& m) {
    const fs::path p = machine_record_path(dir, m);
    std::ifstream in(p);
    if (!in) return std::nullopt;
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw core::input_error({p.string()}, std::string("invalid JSON: ") + e.what(), "a machine record written by --update-baseline");
    }
}

}  // namespace neuroloop::app
