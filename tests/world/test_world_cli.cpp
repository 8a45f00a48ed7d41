// The world through the CLI: a blow-up names the body and the time, and a run is reproducible.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../test_util.hpp"

namespace neuroloop::test {

namespace {
std::string snake_scene(const temp_dir& d, const std::string& physics, double z) {
    return d.file("scene.yaml", fmt::format(R"(duration_s: 0.5
world:
  physics: {{{}}}
  robots:
    - name: snake
      urdf: {}
      xyz_m: [0, 0, {}]
      rpy_deg: [20, 10, 0]
      initial_deg: {{joint_1: 30, joint_2: -20, joint_3: 40}}
      self_collide: true
  objects:
    - {{name: floor, kind: ground}}
)",
                                            physics, source("models/neurosnake/neurosnake.urdf"), z));
}

std::string rows_with(const std::string& csv, const std::string& key) {
    std::string out;
    std::size_t pos = 0;
    while ((pos = csv.find('\n', pos)) != std::string::npos) {
        const std::size_t end = csv.find('\n', pos + 1);
        const std::string line = csv.substr(pos + 1, end == std::string::npos ? std::string::npos : end - pos - 1);
        if (line.find(key) != std::string::npos) out += line + "\n";
        pos = end;
    }
    return out;
}
}  // namespace

TEST(WorldCli, a_runaway_body_exits_3_naming_the_body_and_time) {
    temp_dir d;
    const auto scene = snake_scene(d, "gravity_mps2: [0, 0, -1.0e6]", 1.0);
    const auto r = run_neuroloop("run " + scene + " --out " + d / "r");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("numerical failure in world.snake."), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("exceeds 50 m/s"), std::string::npos) << r.output;
    EXPECT_NE(read_file(d / "r" + "/events.csv").find("numerical_failure"), std::string::npos);
}

TEST(WorldCli, the_same_seed_gives_the_same_joint_traces) {
    temp_dir d;
    const auto scene = snake_scene(d, "step_ms: 0.5", 0.2);  // dropped, tumbling onto the ground
    for (const char* run : {"a", "b"}) ASSERT_EQ(run_neuroloop("run " + scene + " --out " + d / run).status, 0);
    const std::string a = read_file(d / "a" + "/traces.csv"), b = read_file(d / "b" + "/traces.csv");
    const std::string joints = rows_with(a, ".angle");
    ASSERT_GT(joints.size(), 1000u);
    EXPECT_EQ(joints, rows_with(b, ".angle"));
    EXPECT_EQ(rows_with(a, "pos.z"), rows_with(b, "pos.z"));
    EXPECT_EQ(read_file(d / "a" + "/events.csv").size(), read_file(d / "b" + "/events.csv").size());
}

}  // namespace neuroloop::test
