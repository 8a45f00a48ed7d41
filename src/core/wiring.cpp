#include "neuroloop/core/wiring.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

namespace neuroloop::core {

namespace {

/// Columns on a terminal: UTF-8 continuation bytes take none (names may hold any text).
std::size_t width(const std::string& s) {
    return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

constexpr const char* none = "—";

}  // namespace

std::string wiring_table(const signal_bus& bus) {
    using row = std::array<std::string, 4>;
    std::vector<row> rows{{"channel", "writer", "readers", "rate"}};
    for (std::size_t i = 0; i < bus.names().size(); ++i) {
        const auto w = bus.writer(i);
        std::string readers;
        for (const auto& r : bus.readers(i)) readers += (readers.empty() ? "" : ", ") + bus.component_of(r.who).who;
        std::string rate = none;
        if (w)
            if (const auto& hz = bus.component_of(*w).rate_hz) rate = fmt::format("{:g} Hz", *hz);
        rows.push_back({bus.names()[i], w ? bus.component_of(*w).who : none, readers.empty() ? none : readers, rate});
    }
    std::array<std::size_t, 4> widths{};
    for (const auto& r : rows)
        for (std::size_t c = 0; c < r.size(); ++c) widths[c] = std::max(widths[c], width(r[c]));
    std::string out;
    for (const auto& r : rows) {
        std::string line;
        for (std::size_t c = 0; c < r.size(); ++c) line += r[c] + (c + 1 < r.size() ? std::string(widths[c] - width(r[c]) + 2, ' ') : "");
        out += line + "\n";
    }
    return out;
}

std::vector<std::string> unread_outputs(const signal_bus& bus) {
    // outputs named at one place by one writer, in declaration order
    struct group {
        signal_bus::component who;
        source_loc loc;
        std::vector<std::size_t> channels;
        bool read = false;
    };
    std::vector<group> groups;
    for (std::size_t i = 0; i < bus.names().size(); ++i) {
        const auto& at = bus.named_at(i);
        if (!at || !bus.writer(i)) continue;
        auto g = std::find_if(groups.begin(), groups.end(), [&](const group& x) {
            return x.who == *bus.writer(i) && x.loc.file == at->file && x.loc.line == at->line && x.loc.col == at->col;
        });
        if (g == groups.end()) g = groups.insert(groups.end(), {*bus.writer(i), *at, {}, false});
        g->channels.push_back(i);
        g->read |= !bus.readers(i).empty();
    }
    std::vector<std::string> out;
    for (const auto& g : groups) {
        if (g.read) continue;
        const auto& who = bus.component_of(g.who).who;
        const auto& first = bus.names()[g.channels.front()];
        out.push_back(g.channels.size() == 1
                          ? fmt::format("{}: warning: {} writes '{}', which nothing reads", g.loc.str(), who, first)
                          : fmt::format("{}: warning: {} writes {} signals ('{}', …), none of which anything reads", g.loc.str(), who, g.channels.size(), first));
    }
    return out;
}

}  // namespace neuroloop::core
