// A scene's `figure:` names a figure kind of tools/plot_run.py; it never runs a program the scene
// names, since a scene file from someone else must not execute code.
#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "neuroloop/scenario/figures.hpp"
#include "scenario_errors.hpp"

using namespace neuroloop::test;

TEST(figure, a_program_named_by_the_scene_is_not_run) {
    temp_dir d;
    const std::string planted = d / "planted";
    const auto scene = d.file("s.yaml", "name: s\nduration_s: 0.01\nfigure: /usr/bin/touch " + planted + "\n");
    const auto r = run_neuroloop("run " + scene + " --out " + d / "r");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("s.yaml:3:9: figure: not a figure kind (expected a figure of tools/plot_run.py: 'pursuit', "), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(planted));
}

TEST(figure, a_misspelt_kind_is_a_located_error_with_a_suggestion) {
    temp_dir d;
    const auto e = error_of(d, "name: s\nfigure: pursiut\n");
    EXPECT_NE(e.find("scene.yaml:2:9: figure: not a figure kind, did you mean 'pursuit'?"), std::string::npos) << e;
}

TEST(figure, the_kinds_are_those_plot_run_draws) {
    // the `figures = {"pursuit": pursuit, ...}` table in main() of tools/plot_run.py
    const std::string script = read_file(source("tools/plot_run.py"));
    std::smatch table;
    ASSERT_TRUE(std::regex_search(script, table, std::regex(R"(figures = \{([^}]*)\})")));
    std::vector<std::string> drawn;
    const std::string entries = table[1];
    const std::regex key(R"re("([a-z_]+)":)re");
    for (auto it = std::sregex_iterator(entries.begin(), entries.end(), key); it != std::sregex_iterator(); ++it) drawn.push_back((*it)[1]);
    EXPECT_EQ(neuroloop::scenario::figure_kinds(), drawn);
}

TEST(figure, a_shipped_scene_names_its_figure_by_kind) {
    const auto spec = neuroloop::scenario::read_scenario(source("scenes/snake_pursuit.yaml"));
    EXPECT_EQ(spec.figure, "pursuit");
}
