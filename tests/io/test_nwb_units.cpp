#include <gtest/gtest.h>

#include "neuroloop/io/nwb_file.hpp"

using neuroloop::io::unit_of_probe;

TEST(nwb_units, channels_get_the_units_scenes_readme_gives_them) {
    const std::pair<const char*, const char*> cases[] = {
        {"world.dog.head_pan.angle", "radians"},   {"world.dog.head_pan.velocity", "radians/second"},
        {"world.dog.pos.x", "meters"},             {"world.snake.com.z", "meters"},
        {"world.dog.imu.yaw", "radians"},          {"world.dog.imu.wz", "radians/second"},
        {"world.dog.imu.az", "meters/second^2"},   {"world.dog.head.touch", "newtons"},
        {"world.target.frequency_hz", "hertz"},    {"brain.exc[3].v", "volts"},
        {"sense.v1.p3", "n/a"},                    {"brain.exc[3].g_exc", "n/a"},
        {"world.position_error", "n/a"},
    };
    for (const auto& [probe, unit] : cases) EXPECT_EQ(unit_of_probe(probe).unit, unit) << probe;
}

TEST(nwb_units, values_not_in_si_carry_their_conversion) {
    EXPECT_DOUBLE_EQ(unit_of_probe("brain.exc[0].v").conversion, 1e-3);  // recorded in mV
    EXPECT_DOUBLE_EQ(unit_of_probe("tf.bias_deg").conversion, 3.14159265358979323846 / 180);
    EXPECT_DOUBLE_EQ(unit_of_probe("tf.delay_ms").conversion, 1e-3);
    EXPECT_DOUBLE_EQ(unit_of_probe("world.dog.pos.x").conversion, 1);
}
