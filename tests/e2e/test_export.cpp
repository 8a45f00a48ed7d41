// run --export: the flag's bad values, and the exports' place in the run directory (their
// content is read back with h5py by tests/interop).
#include <gtest/gtest.h>

#include <filesystem>

#include "../test_util.hpp"

using namespace neuroloop::test;

TEST(export_cli, an_unknown_format_exits_2_with_the_choices_and_runs_nothing) {
    temp_dir d;
    for (const char* value : {"foo", "nwb,foo"}) {
        const auto r = run_neuroloop("run " + source("scenes/coba.yaml") + " --duration-s 0.05 --export " + value + " --out " + d / "out");
        EXPECT_EQ(r.status, 2) << value;
        EXPECT_NE(r.output.find("--export: foo not in {nwb,sonata}"), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(d / "out")) << value;
    }
}

TEST(export_cli, exports_are_hdf5_files_of_the_run_that_overwrite_replaces) {
    temp_dir d;
    const std::string run = "run " + source("scenes/coba.yaml") + " --duration-s 0.05 --threads 1 --out " + d / "out";
    const auto first = run_neuroloop(run + " --export nwb --export sonata");
    ASSERT_EQ(first.status, 0) << first.output;
    for (const char* name : {"run.nwb", "spikes.h5"}) {
        const auto bytes = read_file(d / ("out/" + std::string(name)));
        ASSERT_GE(bytes.size(), 8u) << name;
        EXPECT_EQ(bytes.substr(0, 8), "\x89HDF\r\n\x1a\n") << name;
        EXPECT_FALSE(std::filesystem::exists(d / ("out/" + std::string(name) + ".part"))) << name;
    }
    // the exports are the run's own files: --overwrite removes them with the rest
    const auto again = run_neuroloop(run + " --overwrite");
    ASSERT_EQ(again.status, 0) << again.output;
    EXPECT_FALSE(std::filesystem::exists(d / "out/run.nwb"));
    EXPECT_FALSE(std::filesystem::exists(d / "out/spikes.h5"));
}
