// Output files: whole rows or nothing published, every write checked, never through a link.
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/io/csv.hpp"
#include "neuroloop/io/output_file.hpp"

using neuroloop::io::output_file;
using neuroloop::io::write_error;
using namespace neuroloop::test;
namespace fs = std::filesystem;

TEST(output_file, close_publishes_and_the_destructor_does_not) {
    temp_dir d;
    {
        output_file f(d / "done.csv");
        f.write("a,b\n");
        f.close();
    }
    EXPECT_EQ(read_file(d / "done.csv"), "a,b\n");
    EXPECT_FALSE(fs::exists(d / "done.csv.part"));
    {
        output_file f(d / "broken.csv");
        f.write("a,b\n");
        f.put("1,2");
        f.end_row();
    }  // as when an exception leaves the run: the rows stay, under the .part name
    EXPECT_FALSE(fs::exists(d / "broken.csv"));
    EXPECT_EQ(read_file(d / "broken.csv.part"), "a,b\n1,2\n");
}

TEST(output_file, a_planted_link_is_refused_and_its_target_untouched) {
    temp_dir d;
    const auto victim = d.file("victim.txt", "precious\n");
    fs::create_symlink(victim, d / "spikes.csv.part");
    fs::create_symlink("/dev/full", d / "traces.csv.part");
    fs::create_symlink(d / "nowhere", d / "events.csv.part");  // dangling: would create the target
    for (const char* name : {"spikes.csv", "traces.csv", "events.csv"}) {
        try {
            output_file f(d / name);
            ADD_FAILURE() << name << " was opened through a link";
        } catch (const write_error& e) {
            EXPECT_NE(std::string(e.what()).find(d / name + ".part"), std::string::npos) << e.what();
        }
    }
    EXPECT_EQ(read_file(victim), "precious\n");
    EXPECT_FALSE(fs::exists(d / "nowhere"));
}

TEST(output_file, a_failed_write_is_an_error_naming_the_file_and_the_reason) {
    temp_dir d;
    // a file-size limit makes write() fail as a full disk does, on a real file
    rlimit old{};
    ::getrlimit(RLIMIT_FSIZE, &old);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 100 * 1024;  // the first 64 KiB block fits, the second does not
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try {
        output_file f(d / "spikes.csv");
        for (int i = 0; i < 200000; ++i) {
            f.put_uint(static_cast<unsigned>(i));
            f.end_row();
        }
        f.close();
    } catch (const write_error& e) {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    EXPECT_NE(message.find(d / "spikes.csv.part"), std::string::npos) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(d / "spikes.csv"));
    // what did reach the file is whole rows
    const std::string kept = read_file(d / "spikes.csv.part");
    ASSERT_FALSE(kept.empty());
    EXPECT_EQ(kept.back(), '\n');
}

TEST(csv, fields_are_quoted_only_when_they_need_it) {
    using neuroloop::io::csv_field;
    EXPECT_EQ(csv_field("exc"), "exc");
    EXPECT_EQ(csv_field("brain.exc[0].v"), "brain.exc[0].v");
    EXPECT_EQ(csv_field("a,b\"c"), "\"a,b\"\"c\"");
    EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
    EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
    EXPECT_EQ(csv_field(""), "");
}

TEST(output_file, a_folder_that_is_a_link_is_refused_and_nothing_lands_where_it_points) {
    // a link named `inputs` planted in a run directory would take the copies of the scene elsewhere
    temp_dir d;
    fs::create_directory(d / "elsewhere");
    fs::create_directory(d / "run");
    fs::create_directory_symlink(d / "elsewhere", d / "run/inputs");
    try {
        output_file f(d / "run/inputs/scene.yaml");
        FAIL() << "created through a link";
    } catch (const write_error& e) {
        EXPECT_NE(std::string(e.what()).find("is a link"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_empty(d / "elsewhere"));
}
