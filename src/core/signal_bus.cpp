#include "neuroloop/core/signal_bus.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"

namespace neuroloop::core {

std::size_t signal_bus::declare(const std::string& name, double initial) {
    if (auto i = find(name)) return *i;
    names_.push_back(name);
    front_.push_back(initial);
    back_.push_back(initial);
    writers_.emplace_back();
    named_.emplace_back();
    readers_.emplace_back();
    return names_.size() - 1;
}

std::optional<std::size_t> signal_bus::find(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    if (it == names_.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names_.begin());
}

signal_bus::component signal_bus::declare_component(const std::string& who, const source_loc& loc, std::optional<double> rate_hz) {
    for (const auto& c : components_)
        if (c.who == who) throw input_error(loc, fmt::format("a second {} (the first at {})", who, c.loc.str()), "a name of its own");
    components_.push_back({who, loc, rate_hz});
    return components_.size() - 1;
}

std::size_t signal_bus::declare_output(const std::string& name, component who, double initial, const source_loc& where) {
    const auto& me = components_[who];
    const source_loc& at = where.file.empty() ? me.loc : where;
    const auto existing = find(name);
    if (!existing && name.rfind("cmd.", 0) == 0) {
        // a command is read by a robot's joint (or a motor program's): one nobody reads is a typo
        std::vector<std::string> commands;
        for (const auto& n : names_)
            if (n.rfind("cmd.", 0) == 0) commands.push_back(n);
        throw input_error(at, fmt::format("{}: no robot or motor program reads '{}'{}", me.who, name, did_you_mean(name, commands)),
                          "cmd.<robot>.<joint> of a movable joint");
    }
    const std::size_t i = declare(name, initial);
    if (writers_[i] && *writers_[i] != who) {
        const auto& first = components_[*writers_[i]];
        throw input_error(at, fmt::format("{} writes '{}', which {} (at {}) writes already", me.who, name, first.who, first.loc.str()),
                          "one writer per signal: a name of its own");
    }
    writers_[i] = who;
    if (!where.file.empty()) named_[i] = where;
    return i;
}

std::size_t signal_bus::declare_input(const std::string& name, component who, double initial, const source_loc& where) {
    const std::size_t i = declare(name, initial);
    auto& readers = readers_[i];
    if (std::none_of(readers.begin(), readers.end(), [&](const input& r) { return r.who == who; }))
        readers.push_back({who, where.file.empty() ? components_[who].loc : where});
    return i;
}

}  // namespace neuroloop::core
