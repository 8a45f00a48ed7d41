#include "provenance.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include <fmt/format.h>
#include <openssl/evp.h>
#include <urdf_parser/urdf_parser.h>

#include "neuroloop/core/error.hpp"
#include "neuroloop/io/output_file.hpp"

namespace neuroloop::loop {

namespace fs = std::filesystem;

namespace {
// the meshes a URDF names, resolved as the URDF loader resolves them (relative to the URDF)
void add_meshes(const std::string& urdf, std::vector<std::pair<std::string, std::string>>& out) {
    const auto model = urdf::parseURDFFile(urdf);
    if (!model) return;  // the world has read it already; a URDF it could not read never gets here
    for (const auto& [name, link] : model->links_) {
        std::vector<urdf::GeometrySharedPtr> shapes;
        for (const auto& v : link->visual_array) shapes.push_back(v->geometry);
        for (const auto& c : link->collision_array) shapes.push_back(c->geometry);
        for (const auto& g : shapes) {
            if (!g || g->type != urdf::Geometry::MESH) continue;
            std::string p = std::static_pointer_cast<urdf::Mesh>(g)->filename;
            if (p.rfind("file://", 0) == 0) p = p.substr(7);
            out.emplace_back("mesh", fs::path(p).is_absolute() ? p : (fs::path(urdf).parent_path() / p).lexically_normal().string());
        }
    }
}

bool is_device_number(const std::string& s) { return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }); }
}  // namespace

std::vector<std::pair<std::string, std::string>> input_files(const scenario::scenario_spec& spec) {
    std::vector<std::pair<std::string, std::string>> out{{"scene", spec.file}};
    if (!spec.brain.file.empty()) out.emplace_back("brain", spec.brain.file);
    for (const auto& f : spec.brain.channel_files) out.emplace_back("channel_file", f);
    for (const auto& r : spec.world.robots) {
        out.emplace_back("urdf", r.urdf);
        add_meshes(r.urdf, out);
    }
    for (const auto& m : spec.motor)
        if (!m.motions_file.empty()) out.emplace_back("motor_file", m.motions_file);
    for (const auto& o : spec.world.objects)
        for (const auto& [key, value] : o.settings)
            if (key == "file" || key.ends_with("_file")) out.emplace_back("image", value.text);
    for (const auto& c : spec.cameras)
        if (!c.source.empty() && !is_device_number(c.source)) out.emplace_back("camera_source", c.source);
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
