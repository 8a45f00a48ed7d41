// A libFuzzer target for one loader, chosen at compile time by NEUROLOOP_FUZZ_LOADER (its index
// in fuzz::loaders), so each loader is its own executable with its own corpus.
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const auto& l = neuroloop::fuzz::loaders[NEUROLOOP_FUZZ_LOADER];
    neuroloop::fuzz::load_input(l, data, size);
    return 0;
}
