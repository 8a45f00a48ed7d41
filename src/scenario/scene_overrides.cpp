// Overrides of a scene's keys (from the Python module's load(..., overrides=)): applied to the
// document before it is read, so every check of the scene applies to them too.
#include <algorithm>

#include <fmt/format.h>

#include "sections.hpp"

namespace neuroloop::scenario {

namespace {

// the override's own marks point into the override text, not the file that errors name: a copy
// without marks makes an error say the key only
YAML::Node without_marks(const YAML::Node& n) {
    if (n.IsScalar()) return YAML::Node(n.Scalar());
    YAML::Node out(n.Type());
    if (n.IsSequence())
        for (const auto& x : n) out.push_back(without_marks(x));
    if (n.IsMap())
        for (const auto& kv : n) out[kv.first.Scalar()] = without_marks(kv.second);
    return out;
}

std::vector<std::string> split_key(const std::string& key) {
    std::vector<std::string> parts;
    std::size_t from = 0;
    for (std::size_t dot; (dot = key.find('.', from)) != std::string::npos; from = dot + 1) parts.push_back(key.substr(from, dot - from));
    parts.push_back(key.substr(from));
    return parts;
}

}  // namespace

void apply_overrides(YAML::Node root, const std::string& overrides, const std::string& file) {
    const auto o = yaml_value::load_text(overrides, "overrides");
    if (!o.is_map()) throw core::input_error({"overrides"}, "not a map", "a map of scene keys to values, e.g. {duration_s: 5}");
    if (!root.IsMap()) throw core::input_error({file}, "the scene is not a map", "a YAML map of the scene's sections");
    for (const auto& kv : o.node()) {
        const std::string key = kv.first.as<std::string>();
        const auto parts = split_key(key);
        if (std::any_of(parts.begin(), parts.end(), [](const auto& p) { return p.empty(); }))
            throw core::input_error({"overrides"}, fmt::format("key '{}' has an empty part", core::echo(key)), "keys such as seed or world.physics.erp");
        YAML::Node at = root;
        for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
            YAML::Node next = at[parts[i]];
            if (!next.IsDefined() || next.IsNull()) {
                next = YAML::Node(YAML::NodeType::Map);
                at[parts[i]] = next;
            }
            if (!next.IsMap())
                throw core::input_error({file}, fmt::format("override '{}': '{}' is not a map in the scene", core::echo(key), core::echo(parts[i])),
                                        "a dotted key through maps, e.g. world.physics.erp");
            at.reset(next);
        }
        at[parts.back()] = without_marks(kv.second);
    }
}

}  // namespace neuroloop::scenario
