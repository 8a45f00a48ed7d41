// Every input that once crashed a loader under fuzzing (tests/fuzz/regressions/<loader>/) must
// now load or be refused with a located input error, in every build, not only the fuzzing one.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../fuzz/fuzz_input.hpp"
#include "../test_util.hpp"

namespace neuroloop {
namespace {

TEST(FuzzRegressions, EveryKeptInputIsAnsweredWithoutCrashing) {
    std::size_t cases = 0;
    for (const auto& l : fuzz::loaders) {
        const std::filesystem::path dir = test::source(std::string("tests/fuzz/regressions/") + l.name);
        if (!std::filesystem::is_directory(dir)) continue;
        for (const auto& f : std::filesystem::directory_iterator(dir)) {
            const std::string bytes = test::read_file(f.path().string());
            SCOPED_TRACE(f.path().string());
            EXPECT_NO_THROW(fuzz::load_input(l, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
            ++cases;
        }
    }
    EXPECT_GT(cases, 0u) << "the regression cases were not found";
}

}  // namespace
}  // namespace neuroloop
