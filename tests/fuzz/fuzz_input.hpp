#pragma once
// The loaders read files, so each fuzz input is written to a file first: `<tree>/input/input.<ext>`
// in a private temporary tree beside links to the project's brains/, models/ and scenes/. An
// input grown from a shipped scene finds `../brains/…` and `../models/…` there, one grown from a
// URDF finds `meshes/…`, one from a brain file finds `channels.yaml`, so references are followed
// and fuzzed too.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "neuroloop/core/error.hpp"
#include "neuroloop/scenario/motion_file.hpp"
#include "neuroloop/scenario/scenario.hpp"
#include "neuroloop/world/robot_model.hpp"

namespace neuroloop::fuzz {

inline const std::filesystem::path& tree() {
    namespace fs = std::filesystem;
    static const struct input_tree {
        fs::path root;
        input_tree() {
            // on a tmpfs where there is one: every input becomes a file
            std::string tmpl = fs::is_directory("/dev/shm") ? "/dev/shm/neuroloop-fuzz-XXXXXX" : "/tmp/neuroloop-fuzz-XXXXXX";
            root = ::mkdtemp(tmpl.data());
            const fs::path src = NEUROLOOP_SOURCE_DIR;
            for (const char* d : {"brains", "models", "scenes"}) fs::create_directory_symlink(src / d, root / d);
            fs::create_directory(root / "input");
            fs::create_directory_symlink(src / "models/aibo/meshes", root / "input/meshes");
            fs::create_symlink(src / "brains/channels.yaml", root / "input/channels.yaml");
        }
        ~input_tree() { fs::remove_all(root); }  // removes the links, not what they point to
    } t;
    return t.root;
}

/// A loader under fuzzing: its name (the target is fuzz_<name>), its inputs' extension and what
/// it does with a file.
struct loader {
    const char* name;
    const char* ext;
    void (*load)(const std::string& path);
};

inline constexpr loader loaders[] = {
    {"scenario", "yaml", [](const std::string& p) { scenario::read_scenario(p); }},
    {"brain", "yaml", [](const std::string& p) { scenario::read_brain_file(p); }},
    {"motion", "yaml", [](const std::string& p) { scenario::read_motion_file(p); }},
    {"urdf", "urdf", [](const std::string& p) { world::load_urdf(p, {"fuzz"}); }},
    {"sdf", "sdf", [](const std::string& p) { world::load_sdf(p, {"fuzz"}); }},
};

/// Writes the input where `l` finds it and loads it. A located input error is the expected
/// answer to bad input; any other exception escapes, and libFuzzer reports it as a crash. With
/// NEUROLOOP_FUZZ_UNLOCATED set to a file, a refusal without a line is appended to it, to be
/// counted (tools/fuzz.sh).
inline void load_input(const loader& l, const std::uint8_t* data, std::size_t size) {
    const std::string path = (tree() / "input" / (std::string("input.") + l.ext)).string();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        l.load(path);
    } catch (const core::input_error& e) {
        static const char* unlocated = std::getenv("NEUROLOOP_FUZZ_UNLOCATED");
        if (unlocated && e.loc().line == 0)
            if (std::FILE* u = std::fopen(unlocated, "a")) {
                std::fprintf(u, "%s\n", std::string(e.what()).substr(0, 300).c_str());
                std::fclose(u);
            }
    }
}

}  // namespace neuroloop::fuzz
