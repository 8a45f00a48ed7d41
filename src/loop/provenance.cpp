#include "provenance.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include <fmt/format.h>
#include <openssl/evp.h>

#include "neuroloop/core/error.hpp"
#include "neuroloop/io/output_file.hpp"
#include "neuroloop/world/robot_model.hpp"

namespace neuroloop::loop {

namespace fs = std::filesystem;

namespace {
// the robot's model file and the meshes it names, as the world resolved them (URIs included)
void add_model_files(const world::robot_spec& r, const std::vector<std::string>& package_path, std::vector<std::pair<std::string, std::string>>& out) {
    const auto model = world::load_robot_model(r.urdf, r.urdf_loc, package_path);
    out.emplace_back(fs::path(model.file).extension() == ".sdf" ? "sdf" : "urdf", model.file);
    for (const auto& link : model.links)
        for (const auto* shapes : {&link.visuals, &link.collisions})
            for (const auto& s : *shapes)
                if (s.mesh) out.emplace_back("mesh", s.mesh->file);
}

bool is_device_number(const std::string& s) { return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }); }
}  // namespace

std::vector<std::pair<std::string, std::string>> input_files(const scenario::scenario_spec& spec) {
    std::vector<std::pair<std::string, std::string>> out{{"scene", spec.file}};
    for (const auto& f : spec.brain_files) out.emplace_back("brain", f);
    for (const auto& f : spec.brain.channel_files) out.emplace_back("channel_file", f);
    for (const auto& r : spec.world.robots) add_model_files(r, spec.world.package_path, out);
    for (const auto& m : spec.motor)
        if (!m.motions_file.empty()) out.emplace_back("motor_file", m.motions_file);
    for (const auto& o : spec.world.objects)
        for (const auto& [key, value] : o.settings)
            if (key == "file" || key.ends_with("_file")) out.emplace_back("image", value.text);
    for (const auto& x : spec.sensors)
        for (const auto& [key, value] : x.settings)
            if (key.ends_with("_file")) out.emplace_back("sensor_" + key, value.text);
    for (const auto& c : spec.cameras)
        if (!c.source.empty() && !is_device_number(c.source) && !c.pushed()) out.emplace_back("camera_source", c.source);
    // a mesh used by several links, or a file named twice, is listed once
    std::vector<std::pair<std::string, std::string>> unique;
    for (auto& e : out)
        if (std::none_of(unique.begin(), unique.end(), [&](const auto& u) { return u.second == e.second; })) unique.push_back(std::move(e));
    return unique;
}

namespace {
using digest_context = std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)>;

digest_context start_sha256() {
    digest_context ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
    EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr);
    return ctx;
}

std::string finish_sha256(EVP_MD_CTX* ctx) {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    EVP_DigestFinal_ex(ctx, digest, &n);
    std::string hex;
    for (unsigned int i = 0; i < n; ++i) hex += fmt::format("{:02x}", digest[i]);
    return hex;
}

std::string sha256_of_text(const std::string& text) {
    const auto ctx = start_sha256();
    EVP_DigestUpdate(ctx.get(), text.data(), text.size());
    return finish_sha256(ctx.get());
}
}  // namespace

std::string sha256_of_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw core::input_error({path}, fmt::format("cannot read it to record its sha256: {}", std::strerror(errno)), "a readable file");
    const auto ctx = start_sha256();
    std::vector<char> block(1 << 16);
    while (in.read(block.data(), static_cast<std::streamsize>(block.size())) || in.gcount() > 0)
        EVP_DigestUpdate(ctx.get(), block.data(), static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw core::input_error({path}, "read error while recording its sha256", "a readable file");
    return finish_sha256(ctx.get());
}

provenance record_provenance(const scenario::scenario_spec& spec, const std::vector<std::string>& command_line, const std::string& out_dir) {
    provenance p{command_line, {}};
    const fs::path inputs = fs::path(out_dir) / "inputs";
    for (const auto& [role, path] : input_files(spec)) {
        // a scene given as text, or with overrides, is recorded as it was read
        const bool as_read = role == "scene" && !spec.text.empty();
        input_record r{role, path, as_read ? sha256_of_text(spec.text) : sha256_of_file(path), ""};
        if (role == "scene" || role == "brain" || role == "channel_file") {
            // flat copies by file name; a second file of the same name gets a number in front
            std::string name = fs::path(path).filename().string();
            for (int k = 2; std::any_of(p.inputs.begin(), p.inputs.end(), [&](const auto& x) { return x.copy == "inputs/" + name; }); ++k)
                name = fmt::format("{}-{}", k, fs::path(path).filename().string());
            fs::create_directories(inputs);
            if (as_read) {
                io::write_file((inputs / name).string(), spec.text);
            } else {
                std::ifstream in(path, std::ios::binary);
                io::write_file((inputs / name).string(), std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
            }
            r.copy = "inputs/" + name;
        }
        p.inputs.push_back(std::move(r));
    }
    return p;
}

}  // namespace neuroloop::loop
