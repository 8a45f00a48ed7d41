// Scene objects: the actor's script drives its published state and its events, LEDs glow only
// while on, and every robot link and object appears in the visuals the renderer draws.
#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/world/world.hpp"

namespace neuroloop::world {
namespace {

object_spec object(const std::string& name, const std::string& kind, core::settings settings, std::vector<timed_action> script = {}) {
    object_spec o;
    o.name = name, o.kind = kind, o.settings = std::move(settings), o.script = std::move(script);
    return o;
}

timed_action act(double at, const std::string& what, core::settings s = {}) { return {at, what, std::move(s), {}}; }

struct scene {
    core::signal_bus bus;
    std::unique_ptr<world> w;
    explicit scene(world_spec spec) : w(std::make_unique<world>(spec, 1000, 1, bus)) { bus.publish(); }
    double at(double t_s, const std::string& channel) {
        for (core::tick t = 1000; t <= static_cast<core::tick>(t_s * 1e6); t += 1000) w->advance(t, bus), bus.publish();
        return bus.read(*bus.find(channel));
    }
};

}  // namespace

TEST(SceneObjects, the_actor_follows_its_script_and_reports_each_action) {
    world_spec spec;
    spec.objects.push_back(object("actor", "actor", {{"xyz_m", {"4 0 0", {}}}},
                                  {act(0.5, "walk_to", {{"x_m", {"1.5", {}}}, {"y_m", {"0", {}}}}), act(3.5, "raise_bat"),
                                   act(5.0, "lower_bat"), act(6.0, "offer_bone"), act(7.0, "say", {{"text", {"good dog", {}}}})}));
    scene s(spec);
    EXPECT_DOUBLE_EQ(s.bus.read(*s.bus.find("world.actor.pos.x")), 4.0);
    EXPECT_NEAR(s.at(3.0, "world.actor.pos.x"), 1.5, 1e-9);  // 2.5 m at 1 m/s: arrived at 3.0 s
    EXPECT_EQ(s.bus.read(*s.bus.find("world.actor.bat")), 0);
    EXPECT_NEAR(s.at(4.2, "world.actor.bat"), 1.0, 1e-9);     // raised over 0.6 s
    EXPECT_NEAR(s.at(5.8, "world.actor.bat"), 0.0, 1e-9);     // lowered
    EXPECT_NEAR(s.at(6.3, "world.actor.bone"), 0.5, 1e-9);    // half way through a smooth 0.6 s offer
    s.at(7.1, "world.actor.bone");
    std::vector<std::string> seen;
    for (const auto& e : s.w->events()) seen.push_back(e.event + "@" + std::to_string(static_cast<int>(e.t_ms)));
    EXPECT_EQ(seen, (std::vector<std::string>{"walk_to@500", "raise_bat@3500", "lower_bat@5000", "offer_bone@6000", "say@7000"}));
    EXPECT_EQ(s.w->events().back().detail, "good dog");
}

TEST(SceneObjects, an_unknown_action_is_an_input_error) {
    world_spec spec;
    spec.objects.push_back(object("actor", "actor", {}, {{1, "rase_bat", {}, {"scene.yaml", 12, 9}}}));
    core::signal_bus bus;
    try {
        world w(spec, 1000, 1, bus);
        FAIL();
    } catch (const core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("scene.yaml:12:9"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("did you mean 'raise_bat'"), std::string::npos) << e.what();
    }
}

TEST(SceneObjects, leds_glow_only_while_on_and_robots_are_drawn_link_by_link) {
    world_spec spec;
    spec.objects.push_back(object("led", "blinker", {{"frequency_hz", {"10", {}}}, {"radius_m", {"0.02", {}}}, {"xyz_m", {"1 0 0.3", {}}}}));
    robot_spec r;
    r.name = "dog";
    r.urdf = test::source("models/aibo/aibo.urdf");
    spec.robots.push_back(r);
    scene s(spec);
    std::vector<visual> v;
    s.at(0.02, "world.led.on");  // first half of the 100 ms period: on
    s.w->visuals(v);
    std::size_t robot_visuals = 0;
    for (const auto& l : s.w->robot_model_of("dog")->links) robot_visuals += l.visuals.size();
    ASSERT_EQ(v.size(), robot_visuals + 1);
    EXPECT_TRUE(v.back().emissive);
    EXPECT_NEAR(v.back().pose.translation().x(), 1.0, 1e-12);
    s.at(0.07, "world.led.on");
    s.w->visuals(v);
    EXPECT_FALSE(v.back().emissive);
    EXPECT_LT(v.back().rgba[0], 0.5f);
}

}  // namespace neuroloop::world
