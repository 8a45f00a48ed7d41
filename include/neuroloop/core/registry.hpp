#pragma once
// A list of factories by name: how neuron models, transfer functions and world objects are
// registered, each module keeping its one visible list.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace neuroloop::core {

template <class Factory>
class registry {
public:
    registry(std::initializer_list<std::pair<std::string, Factory>> entries) : entries_(entries) {}

    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : entries_) out.push_back(e.first);
        return out;
    }
    /// The factory registered as `name`, or nullptr.
    const Factory* find(std::string_view name) const {
        for (const auto& e : entries_)
            if (e.first == name) return &e.second;
        return nullptr;
    }

private:
    std::vector<std::pair<std::string, Factory>> entries_;
};

}  // namespace neuroloop::core
