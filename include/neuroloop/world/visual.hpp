#pragma once
// What the world looks like at an instant: shapes at poses, for the renderer. Robots contribute
// their links' URDF visuals; objects their own (a lit LED is emissive, a backdrop textured).
#include <array>
#include <string>

#include "neuroloop/world/robot_model.hpp"

namespace neuroloop::world {

struct visual {
    const shape* geometry = nullptr;  ///< kind, size and mesh; its origin is already in `pose`
    transform pose = transform::Identity();
    std::array<float, 4> rgba{0.8f, 0.8f, 0.8f, 1};
    bool emissive = false;            ///< drawn at full colour, unlit (LEDs)
    const std::string* texture = nullptr;  ///< image file mapped onto a box's +x face, or nullptr
};

}  // namespace neuroloop::world
