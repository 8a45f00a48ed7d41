#pragma once
// The live page's files (src/loop/live/page/), built into the binary by embed_page.cmake, so that
// the server reads nothing from disk and the page needs nothing from the network.
#include <span>
#include <string_view>

namespace neuroloop::loop::live_page {

struct asset {
    std::string_view path;  ///< as requested: "/", "/live.js", …
    std::string_view type;  ///< its Content-Type
    std::string_view body;
};

std::span<const asset> assets();

}  // namespace neuroloop::loop::live_page
