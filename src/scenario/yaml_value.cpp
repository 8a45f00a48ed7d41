#include "yaml_value.hpp"

#include <sstream>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>

#include "neuroloop/core/input_file.hpp"
#include "neuroloop/core/suggest.hpp"
#include "neuroloop/core/text.hpp"

namespace neuroloop::scenario {

namespace fs = std::filesystem;

yaml_value::yaml_value(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
    // yaml-cpp keeps both of a key written twice and finds the first: refuse the second, which
    // someone wrote expecting it to count
    if (!node_.IsMap()) return;
    std::unordered_map<std::string, YAML::Mark> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        if (!it->first.IsScalar()) continue;
        const auto [first, fresh] = seen.emplace(it->first.Scalar(), it->first.Mark());
        if (fresh) continue;
        const YAML::Mark m = it->first.Mark();
        throw core::input_error({file_, m.line + 1, m.column + 1},
                                fmt::format("{}key '{}' given a second time (first at line {})", path_.empty() ? "" : path_ + ": ", it->first.Scalar(),
                                            first->second.line + 1),
                                "each key once in a map");
    }
}

yaml_value yaml_value::load_file(const std::string& file, const source_loc& named_at, const std::string& what) {
    return load_text(core::read_input_file(file, named_at, what), file);
}

yaml_value yaml_value::load_text(const std::string& text, const std::string& file) {
    try {
        return yaml_value(YAML::Load(text), file, "");
    } catch (const YAML::DeepRecursion& e) {
        // yaml-cpp stops deep nesting rather than overflow the stack, but its message says "bad file"
        throw core::input_error({file, e.mark.line + 1, e.mark.column + 1}, "nested too deeply for the YAML reader",
                                "lists and maps nested a few levels deep");
    } catch (const YAML::Exception& e) {
        throw core::input_error({file, e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg, "well-formed YAML");
    }
}

source_loc yaml_value::loc() const {
    const YAML::Mark m = node_.Mark();
    // an empty document's root has no mark: it is the file from its start
    if (m.line < 0) return path_.empty() ? source_loc{file_, 1, 1} : source_loc{file_};
    return {file_, m.line + 1, m.column + 1};
}

void yaml_value::fail(const std::string& what, const std::string& expected) const {
    throw core::input_error(loc(), path_.empty() ? what : path_ + ": " + what, expected);
}

namespace {
std::string describe(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + core::echo(n.Scalar()) + "'";
    if (n.IsMap()) return "a map";
    if (n.IsSequence()) return "a list";
    return "nothing";
}
std::string range_text(double lo, double hi) {
    if (lo > -1e300 && hi < 1e300) return fmt::format("a number in [{}, {}]", lo, hi);
    if (lo > -1e300) return fmt::format("a number >= {}", lo);
    if (hi < 1e300) return fmt::format("a number <= {}", hi);
    return "a number";
}
}  // namespace

double yaml_value::as_number(double lo, double hi) const {
    double v = 0;
    if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, v) || !std::isfinite(v))
        fail(fmt::format("got {}", describe(node_)), range_text(lo, hi));
    if (v < lo || v > hi) fail(fmt::format("out of range (got {})", v), range_text(lo, hi));
    return v;
}

std::size_t yaml_value::as_count(std::size_t lo, std::size_t hi) const {
    long long v = 0;
    if (!node_.IsScalar() || !YAML::convert<long long>::decode(node_, v))
        fail(fmt::format("got {}", describe(node_)), "a whole number");
    if (v < 0 || static_cast<std::size_t>(v) < lo || static_cast<std::size_t>(v) > hi)
        fail(fmt::format("out of range (got {})", v),
             hi == SIZE_MAX ? fmt::format("a whole number >= {}", lo) : fmt::format("a whole number in [{}, {}]", lo, hi));
    return static_cast<std::size_t>(v);
}

std::string yaml_value::as_string() const {
    if (!node_.IsScalar()) fail(fmt::format("got {}", describe(node_)), "a string");
    // YAML is UTF-8: a stray byte would otherwise reach names in every output and summary.json
    if (const auto bad = core::first_invalid_utf8(node_.Scalar()))
        fail(fmt::format("byte {} is not UTF-8 (0x{:02X})", *bad + 1, static_cast<unsigned char>(node_.Scalar()[*bad])), "UTF-8 text");
    return node_.Scalar();
}

bool yaml_value::as_bool() const {
    bool b = false;
    if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, b)) fail(fmt::format("got {}", describe(node_)), "true or false");
    return b;
}

void yaml_value::require_map() const {
    if (!node_.IsMap()) fail(fmt::format("got {}", describe(node_)), "a map of keys");
}

bool yaml_value::has(const std::string& key) const {
    require_map();
    asked_->push_back(key);
    return static_cast<bool>(std::as_const(node_)[key]);
}

std::optional<yaml_value> yaml_value::get(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    return yaml_value(std::as_const(node_)[key], file_, path_.empty() ? key : path_ + "." + key);
}

yaml_value yaml_value::at(const std::string& key) const {
    if (auto v = get(key)) return *v;
    fail(fmt::format("missing key '{}'", key), "'" + key + "' in this map");
}

double yaml_value::number(const std::string& key, double fallback, double lo, double hi) const {
    if (auto v = get(key)) return v->as_number(lo, hi);
    return fallback;
}

std::string yaml_value::string(const std::string& key, const std::string& fallback) const {
    if (auto v = get(key)) return v->as_string();
    return fallback;
}

std::vector<std::pair<std::string, yaml_value>> yaml_value::entries() const {
    require_map();
    std::vector<std::pair<std::string, yaml_value>> out;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        const std::string key = it->first.Scalar();
        asked_->push_back(key);
        out.emplace_back(key, yaml_value(it->second, file_, path_.empty() ? key : path_ + "." + key));
    }
    return out;
}

std::vector<yaml_value> yaml_value::items() const {
    if (!node_.IsSequence()) fail(fmt::format("got {}", describe(node_)), "a list");
    std::vector<yaml_value> out;
    for (std::size_t i = 0; i < node_.size(); ++i) out.emplace_back(node_[i], file_, fmt::format("{}[{}]", path_, i));
    return out;
}

std::vector<yaml_value> yaml_value::named_items(const std::string& what) const {
    auto out = items();
    std::vector<std::pair<std::string, source_loc>> seen;
    for (const auto& item : out) {
        const auto name = item.is_map() ? item.get("name") : std::nullopt;
        if (!name || !name->is_scalar()) continue;
        const std::string n = name->as_string();
        for (const auto& [earlier, at] : seen)
            if (earlier == n)  // worded as the signal bus words a second component of one name
                throw core::input_error(item.loc(), fmt::format("a second {} '{}' (the first at {})", what, core::echo(n, 80), at.str()), "a name of its own");
        seen.emplace_back(n, item.loc());
    }
    return out;
}

void yaml_value::finish() const {
    require_map();
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        const std::string key = it->first.Scalar();
        if (std::find(asked_->begin(), asked_->end(), key) != asked_->end()) continue;
        const YAML::Mark m = it->first.Mark();
        std::vector<std::string> known(asked_->begin(), asked_->end());
        std::sort(known.begin(), known.end());
        known.erase(std::unique(known.begin(), known.end()), known.end());
        throw core::input_error({file_, m.line + 1, m.column + 1},
                                fmt::format("{}unknown key '{}'{}", path_.empty() ? "" : path_ + ": ", core::echo(key), core::did_you_mean(key, known)),
                                "one of " + core::one_of(known));
    }
}

std::string yaml_value::as_input_file(const std::string& relative_to_file, const std::string& what, std::uintmax_t max_bytes) const {
    const std::string file = resolve_path(as_string(), relative_to_file);
    core::require_regular_file(file, loc(), path_.empty() ? what : path_ + ": " + what, max_bytes);
    return file;
}

std::string resolve_path(const std::string& path, const std::string& relative_to_file) {
    const fs::path p(path);
    if (p.is_absolute()) return path;
    return (fs::path(relative_to_file).parent_path() / p).lexically_normal().string();
}

std::size_t yaml_value::as_choice(std::initializer_list<const char*> choices, const std::string& what) const {
    const std::string s = as_string();
    const std::vector<std::string> names(choices.begin(), choices.end());
    for (std::size_t i = 0; i < names.size(); ++i)
        if (s == names[i]) return i;
    fail(fmt::format("unknown {} '{}'{}", what, core::echo(s), core::did_you_mean(s, names)), core::one_of(names));
}

std::array<double, 3> yaml_value::as_triple(double lo, double hi) const {
    if (node_.IsScalar()) {  // the spelling of free-form settings, "x y z", read the same
        std::istringstream in(as_string());
        std::array<double, 3> t{};
        if (!(in >> t[0] >> t[1] >> t[2]) || !(in >> std::ws).eof())
            fail(fmt::format("got '{}'", core::echo(as_string())), "a list of three numbers, e.g. [0, 0, 0.5]");
        for (const double x : t)
            if (!(x >= lo && x <= hi)) fail(fmt::format("{} is outside {} .. {}", x, lo, hi), "a list of three numbers, e.g. [0, 0, 0.5]");
        return t;
    }
    const auto xs = items();
    if (xs.size() != 3) fail(fmt::format("{} numbers given", xs.size()), "a list of three numbers, e.g. [0, 0, 0.5]");
    return {xs[0].as_number(lo, hi), xs[1].as_number(lo, hi), xs[2].as_number(lo, hi)};
}

}  // namespace neuroloop::scenario
