// The motor program kinds, registered by name in one visible list.
#include <fmt/format.h>

#include "neuroloop/core/registry.hpp"
#include "neuroloop/core/suggest.hpp"
#include "neuroloop/motor/program.hpp"

namespace neuroloop::motor {

std::unique_ptr<program> make_motion_program(const program_spec&, const std::vector<std::string>&, core::signal_bus&, core::signal_bus::component);
std::unique_ptr<program> make_cpg_program(const program_spec&, const std::vector<std::string>&, core::signal_bus&, core::signal_bus::component);

namespace {
using factory = std::unique_ptr<program> (*)(const program_spec&, const std::vector<std::string>&, core::signal_bus&, core::signal_bus::component);
const core::registry<factory>& kinds() {
    static const core::registry<factory> list{{"motion", make_motion_program}, {"cpg", make_cpg_program}};
    return list;
}
}  // namespace

std::vector<std::string> program_kinds() { return kinds().names(); }

std::unique_ptr<program> make_program(const program_spec& s, const std::vector<std::string>& joints, core::signal_bus& bus, std::optional<double> rate_hz) {
    const factory* make = kinds().find(s.kind);
    if (!make)
        throw core::input_error(s.kind_loc, fmt::format("{}: unknown motor program kind '{}'{}", s.name, s.kind, core::did_you_mean(s.kind, program_kinds())),
                                core::one_of(program_kinds()));
    if (joints.empty()) throw core::input_error(s.robot_loc, fmt::format("{}: no robot '{}' with movable joints in the world", s.name, s.robot), "the name of a robot in world.robots");
    return (*make)(s, joints, bus, bus.declare_component(fmt::format("motor program '{}'", s.name), s.loc, rate_hz));
}

}  // namespace neuroloop::motor
