// The shipped robots as SDF (written from their URDFs by tools/make_sdf.py) are the same robots:
// the same links, masses, inertias, joints and limits once libsdformat has resolved the frames,
// and they stand (the dog) and rest (the snake) at the same height through the CLI.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/world/robot_model.hpp"

namespace neuroloop::world {
namespace {

double total_mass(const robot_model& r) {
    double m = 0;
    for (const auto& l : r.links) m += l.mass;
    return m;
}

void expect_same_robot(const std::string& name) {
    const auto urdf = load_urdf(test::source(fmt::format("models/{0}/{0}.urdf", name)), {});
    const auto sdf = load_robot_model(test::source(fmt::format("models/{0}/{0}.sdf", name)), {});
    EXPECT_EQ(sdf.name, urdf.name);
    EXPECT_EQ(sdf.links.at(static_cast<std::size_t>(sdf.root)).name, urdf.links.at(static_cast<std::size_t>(urdf.root)).name);
    EXPECT_NEAR(total_mass(sdf), total_mass(urdf), 1e-9);
    ASSERT_EQ(sdf.links.size(), urdf.links.size());
    // both list parents first, but each its own way among siblings: links and joints are matched by name
    for (const auto& u : urdf.links) {
        SCOPED_TRACE("link " + u.name);
        const int k = sdf.link_index(u.name);
        ASSERT_GE(k, 0);
        const auto& s = sdf.links[static_cast<std::size_t>(k)];
        EXPECT_NEAR(s.mass, u.mass, 1e-12);
        EXPECT_TRUE(s.inertia.isApprox(u.inertia, 1e-12)) << s.inertia << "\nvs\n" << u.inertia;
        EXPECT_TRUE(s.inertial.matrix().isApprox(u.inertial.matrix(), 1e-12));
        ASSERT_EQ(s.visuals.size(), u.visuals.size());
        ASSERT_EQ(s.collisions.size(), u.collisions.size());
        for (std::size_t k = 0; k < u.collisions.size(); ++k) {
            EXPECT_EQ(s.collisions[k].kind, u.collisions[k].kind);
            EXPECT_TRUE(s.collisions[k].size.isApprox(u.collisions[k].size, 1e-12));
            EXPECT_TRUE(s.collisions[k].origin.matrix().isApprox(u.collisions[k].origin.matrix(), 1e-12));
        }
        for (std::size_t k = 0; k < u.visuals.size(); ++k) {
            EXPECT_EQ(s.visuals[k].mesh != nullptr, u.visuals[k].mesh != nullptr);
            if (u.visuals[k].mesh) EXPECT_EQ(s.visuals[k].mesh->file, u.visuals[k].mesh->file);
            EXPECT_NEAR(s.visuals[k].rgba[0], u.visuals[k].rgba[0], 1e-6);
        }
    }
    ASSERT_EQ(sdf.joints.size(), urdf.joints.size());
    for (const auto& u : urdf.joints) {
        SCOPED_TRACE("joint " + u.name);
        // SDF names links and joints in one namespace: a fixed joint named like its link is NAME_joint
        const int k = sdf.joint_index(u.kind == joint_kind::fixed && urdf.link_index(u.name) >= 0 ? u.name + "_joint" : u.name);
        ASSERT_GE(k, 0);
        const auto& s = sdf.joints[static_cast<std::size_t>(k)];
        EXPECT_EQ(s.kind, u.kind);
        EXPECT_EQ(sdf.links[static_cast<std::size_t>(s.parent)].name, urdf.links[static_cast<std::size_t>(u.parent)].name);
        EXPECT_EQ(sdf.links[static_cast<std::size_t>(s.child)].name, urdf.links[static_cast<std::size_t>(u.child)].name);
        if (u.actuated()) EXPECT_TRUE(s.axis.isApprox(u.axis, 1e-12)) << s.axis.transpose() << " vs " << u.axis.transpose();
        EXPECT_TRUE(s.origin.matrix().isApprox(u.origin.matrix(), 1e-12)) << s.origin.matrix() << "\nvs\n" << u.origin.matrix();
        EXPECT_DOUBLE_EQ(s.lower, u.lower);
        EXPECT_DOUBLE_EQ(s.upper, u.upper);
        EXPECT_DOUBLE_EQ(s.effort, u.effort);
        EXPECT_DOUBLE_EQ(s.velocity, u.velocity);
    }
}

// the root link's height after 1 s of a run of `scene`, from its traces
double height_after_1s(const test::temp_dir& d, const std::string& scene, const std::string& robot, const std::string& out) {
    const auto r = test::run_neuroloop("run " + scene + " --out " + d / out);
    EXPECT_EQ(r.status, 0) << r.output;
    const auto traces = test::read_traces(d / out, "world." + robot + ".pos.z");
    const auto z = traces.find("world." + robot + ".pos.z");
    if (z == traces.end() || z->second.empty()) {
        ADD_FAILURE() << "no world." << robot << ".pos.z in " << d / out;
        return 0;
    }
    EXPECT_EQ(z->second.rbegin()->first, 1000) << "the last trace row is not at 1 s";
    return z->second.rbegin()->second;
}

}  // namespace

TEST(SdfModels, the_sdf_dog_is_the_urdf_dog) { expect_same_robot("aibo"); }

TEST(SdfModels, the_sdf_snake_is_the_urdf_snake) { expect_same_robot("neurosnake"); }

TEST(SdfModels, the_sdf_dog_stands_at_the_urdf_dogs_height) {
    test::temp_dir d;
    const std::string urdf = test::source("models/aibo/aibo.urdf");
    const auto urdf_scene = test::scene_variant(d, "dog_stand.yaml", {{"duration_s: 60", "duration_s: 1"}});
    const double from_urdf = height_after_1s(d, urdf_scene, "dog", "urdf");
    test::temp_dir e;
    const auto sdf_scene = test::scene_variant(e, "dog_stand.yaml", {{"duration_s: 60", "duration_s: 1"}, {"urdf: " + urdf, "model: " + test::source("models/aibo/aibo.sdf")}});
    const double from_sdf = height_after_1s(e, sdf_scene, "dog", "sdf");
    EXPECT_GT(from_urdf, 0.1) << "the URDF dog did not stand";
    EXPECT_NEAR(from_sdf, from_urdf, 1e-3);
}

TEST(SdfModels, the_sdf_snake_rests_at_the_urdf_snakes_height) {
    test::temp_dir d;
    double z[2];
    for (int k = 0; k < 2; ++k) {
        const std::string key = k == 0 ? "urdf" : "model", file = k == 0 ? "neurosnake.urdf" : "neurosnake.sdf";
        const auto scene = d.file(fmt::format("snake_{}.yaml", k), fmt::format(R"(duration_s: 1
trace_interval_ms: 10
world:
  robots:
    - {{name: snake, {}: {}, xyz_m: [0, 0, 0.05]}}
  objects:
    - {{name: floor, kind: ground}}
)",
                                                                              key, test::source("models/neurosnake/" + file)));
        z[k] = height_after_1s(d, scene, "snake", key);
    }
    EXPECT_GT(z[0], 0.005) << "the snake sank into the floor";
    EXPECT_LT(z[0], 0.05) << "the snake did not fall onto the floor";
    EXPECT_NEAR(z[1], z[0], 1e-3);
}

}  // namespace neuroloop::world
