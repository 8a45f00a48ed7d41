// The object kinds a scene may use, registered by name in one visible list.
#include "neuroloop/core/registry.hpp"
#include "neuroloop/world/world.hpp"
#include "scene_object.hpp"

namespace neuroloop::world {

namespace {
const core::registry<object_factory>& kinds() {
    static const core::registry<object_factory> list{
        {"ground", make_ground},         {"box", make_box},         {"pole", make_pole},   {"image", make_image},
        {"oscillator", make_oscillator}, {"blinker", make_blinker}, {"actor", make_actor},
    };
    return list;
}
}  // namespace

const object_factory* find_object_kind(const std::string& kind) { return kinds().find(kind); }
std::vector<std::string> object_kinds() { return kinds().names(); }

}  // namespace neuroloop::world
