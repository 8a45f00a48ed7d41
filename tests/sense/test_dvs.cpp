// The DVS emulator: polarity and timing of events at moving edges, threshold crossings between
// frames, the refractory period, noise rates, a 300 Hz LED, seeds, the left/right ratios and the
// blink filter that keeps an LED's events from moving edges'.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "neuroloop/sense/dvs_emulator.hpp"
#include "synthetic_frames.hpp"

using namespace neuroloop::sense;
using neuroloop::core::tick;

namespace {

const cv::Size sensor{128, 128};

dvs_spec quiet() {
    dvs_spec s;
    s.leak_rate_hz = 0;
    s.shot_noise_rate_hz = 0;
    return s;
}

cv::Mat uniform(int level) { return cv::Mat(sensor, CV_8UC1, cv::Scalar(level)); }

// a bright bar (200 on 20) 30 px wide over rows 30..99 whose left side is at x
cv::Mat bar_at(int x) {
    cv::Mat f = uniform(20);
    cv::rectangle(f, cv::Point(x, 30), cv::Point(x + 29, 99), cv::Scalar(200), cv::FILLED);
    return f;
}

// LEDs on a dim background: each is a disk of radius 8 at (32, 64) and (96, 64)
cv::Mat leds(bool left_on, bool right_on) {
    cv::Mat f = uniform(30);
    if (left_on) cv::circle(f, {32, 64}, 8, cv::Scalar(255), cv::FILLED);
    if (right_on) cv::circle(f, {96, 64}, 8, cv::Scalar(255), cv::FILLED);
    return f;
}

// 300 Hz blinking: on for 1/600 s, off for 1/600 s, starting on
bool led_on(tick t) { return (t * 600 / 1000000) % 2 == 0; }

std::vector<dvs_event> run_edge(dvs_emulator& dvs, int frames, tick dt) {
    std::vector<dvs_event> all;
    for (int k = 0; k < frames; ++k) dvs.process(bar_at(10 + 2 * k), k * dt, all);
    return all;
}

}  // namespace

TEST(Dvs, a_bright_bar_moving_right_gives_on_events_ahead_and_off_events_behind) {
    dvs_emulator dvs{quiet()};
    const tick dt = 1000;
    EXPECT_EQ(dvs.process(bar_at(10), 0).size(), 0u);  // the first frame sets the references
    std::size_t on = 0, off = 0;
    for (int k = 1; k < 10; ++k) {
        const int was = 10 + 2 * (k - 1), now = 10 + 2 * k;
        const auto events = dvs.process(bar_at(now), k * dt);
        ASSERT_FALSE(events.empty()) << "frame " << k;
        for (std::size_t i = 0; i < events.size(); ++i) {
            const auto& e = events[i];
            EXPECT_GT(e.t_us, (k - 1) * dt);
            EXPECT_LE(e.t_us, k * dt);
            if (i > 0) {
                EXPECT_LE(events[i - 1].t_us, e.t_us);
            }
            EXPECT_GE(e.y, 30);
            EXPECT_LT(e.y, 100);
            if (e.p > 0) {
                ++on;  // the columns the leading side moved into
                EXPECT_GE(e.x, was + 30);
                EXPECT_LT(e.x, now + 30);
            } else {
                ++off;  // the columns the trailing side left
                EXPECT_GE(e.x, was);
                EXPECT_LT(e.x, now);
            }
        }
    }
    EXPECT_GT(on, 0u);
    EXPECT_GT(off, 0u);
}

TEST(Dvs, crossings_are_timed_along_the_line_between_frames) {
    dvs_spec s = quiet();
    s.threshold_sigma = 0;  // every pixel at C = 0.2
    s.refractory_us = 0;
    dvs_emulator dvs{s};
    dvs.process(uniform(20), 1000);
    const auto events = dvs.process(uniform(200), 11000);
    const float l0 = dvs.log_intensity(20), l1 = dvs.log_intensity(200);
    const int crossings = static_cast<int>(std::floor((l1 - l0) / 0.2f + 1e-6f));
    ASSERT_EQ(events.size(), static_cast<std::size_t>(crossings) * 128 * 128);
    std::vector<tick> pixel0;
    for (const auto& e : events)
        if (e.x == 0 && e.y == 0) pixel0.push_back(e.t_us);
    ASSERT_EQ(pixel0.size(), static_cast<std::size_t>(crossings));
    for (int k = 1; k <= crossings; ++k) {
        // the k-th crossing at L0 + k·C, reported at the next microsecond
        const double at = 1000 + 10000.0 * (k * 0.2) / (static_cast<double>(l1) - l0);
        EXPECT_NEAR(static_cast<double>(pixel0[static_cast<std::size_t>(k - 1)]), std::ceil(at), 1.0) << "crossing " << k;
    }
    for (const auto& e : events) EXPECT_EQ(e.p, 1);
}

TEST(Dvs, the_refractory_period_drops_crossings_and_the_reference_moves_past_them) {
    dvs_spec s = quiet();
    s.threshold_sigma = 0;
    dvs_emulator dvs{s};  // 0.5 ms refractory
    dvs.process(uniform(20), 0);
    const auto burst = dvs.process(uniform(200), 100);
    EXPECT_EQ(burst.size(), 128u * 128u);  // one event a pixel: the others fall within 0.5 ms
    const float l0 = dvs.log_intensity(20), l1 = dvs.log_intensity(200);
    const float expected = l0 + std::floor((l1 - l0) / 0.2f) * 0.2f;
    EXPECT_NEAR(dvs.reference()[0], expected, 1e-4);
    // nothing is owed: holding the frame gives no late events
    EXPECT_EQ(dvs.process(uniform(200), 10000).size(), 0u);
}

TEST(Dvs, the_event_count_falls_as_the_threshold_rises) {
    std::vector<std::size_t> counts;
    for (double c : {0.1, 0.2, 0.4}) {
        dvs_spec s = quiet();
        s.threshold_on = s.threshold_off = c;
        dvs_emulator dvs{s};
        counts.push_back(run_edge(dvs, 10, 40000).size());  // 40 ms frames: crossings > 0.5 ms apart
    }
    std::printf("events at C = 0.1, 0.2, 0.4: %zu %zu %zu\n", counts[0], counts[1], counts[2]);
    EXPECT_GT(counts[0], counts[1]);
    EXPECT_GT(counts[1], counts[2]);
    EXPECT_GT(counts[2], 0u);
    // roughly inversely proportional while the refractory period does not bite
    EXPECT_NEAR(static_cast<double>(counts[0]) / static_cast<double>(counts[1]), 2.0, 0.3);
}

TEST(Dvs, a_300_hz_led_gives_a_burst_at_each_of_its_600_transitions_a_second) {
    dvs_emulator dvs{dvs_spec{}};  // with the default leak and shot noise
    int bursts = 0, transitions = 0, wrong_polarity = 0;
    bool was_on = led_on(0);
    dvs.process(leds(was_on, false), 0);
    for (int k = 1; k <= 600; ++k) {  // 6 kHz frames for 0.1 s
        const tick t = (k * 1000000 + 3000) / 6000;
        const bool on = led_on(t);
        const auto events = dvs.process(leds(on, false), t);
        int n_on = 0, n_off = 0;
        for (const auto& e : events) (e.p > 0 ? n_on : n_off)++;
        if (on != was_on) ++transitions;
        if (n_on + n_off >= 20) {
            ++bursts;
            EXPECT_NE(on, was_on) << "a burst without a transition at t = " << t;
            if ((on && n_off > n_on / 20) || (!on && n_on > n_off / 20)) ++wrong_polarity;
        } else {
            EXPECT_EQ(on, was_on) << "a transition without a burst at t = " << t;
        }
        was_on = on;
    }
    std::printf("LED: %d transitions, %d bursts in 0.1 s\n", transitions, bursts);
    EXPECT_NEAR(bursts, 60, 2);
    EXPECT_EQ(bursts, transitions);
    EXPECT_EQ(wrong_polarity, 0);
}

TEST(Dvs, alpha_left_is_one_when_only_the_left_led_blinks) {
    for (tick window : {tick{0}, tick{10000}}) {
        dvs_spec s;
        s.window_us = window;
        dvs_emulator dvs{s};
        dvs.process(leds(true, true), 0);
        double min_alpha = 1;
        for (int k = 1; k <= 300; ++k) {
            const tick t = (k * 1000000 + 3000) / 6000;
            const bool on = led_on(t);
            dvs.process(leds(on, true), t);  // the right LED stays lit
            if (on != led_on((((k - 1) * 1000000) + 3000) / 6000) || window > 0) {
                const auto r = dvs.ratios();
                if (k > 20) min_alpha = std::min(min_alpha, r.alpha_left);
                // the events' mean column is the left LED's centre, column 32 of 128: 2 · 32.5 / 128 − 1
                if (k > 20) EXPECT_NEAR(r.centroid_x, 2 * 32.5 / 128 - 1, 0.02) << "frame " << k;
                // one LED of radius 8 alone: a spread of a few columns (4 for a filled disk, 5.7 for its rim)
                if (k > 20) EXPECT_LT(r.spread_x, 2 * 6.5 / 128) << "frame " << k;
                EXPECT_NEAR(r.alpha_left + r.alpha_right, r.n_left + r.n_right > 0 ? 1.0 : 0.0, 1e-12);
            }
        }
        EXPECT_GT(min_alpha, 0.98) << "window " << window;
    }
    // both blinking: the halves share the events
    dvs_spec s;
    s.window_us = 10000;
    dvs_emulator dvs{s};
    for (int k = 0; k <= 300; ++k) {
        const tick t = (k * 1000000 + 3000) / 6000;
        dvs.process(leds(led_on(t), led_on(t)), t);
    }
    EXPECT_NEAR(dvs.ratios().alpha_left, 0.5, 0.05);
    // and their columns spread by half the distance between them, 32 of 128 columns: 0.5
    EXPECT_NEAR(dvs.ratios().spread_x, 0.5, 0.02);
    // no events at all: both ratios 0
    dvs_emulator still{quiet()};
    still.process(uniform(50), 0);
    still.process(uniform(50), 1000);
    EXPECT_EQ(still.ratios().alpha_left, 0.0);
    EXPECT_EQ(still.ratios().alpha_right, 0.0);
    EXPECT_EQ(still.ratios().centroid_x, 0.0);
}

// a 50 Hz LED (on for 10 ms of every 20) at column 32 and a bar sweeping back and forth over the right half
TEST(Dvs, blink_hz_counts_the_blinking_led_and_not_the_moving_edges) {
    const auto frame = [](tick t) {
        const bool on = (t / 10000) % 2 == 0;
        cv::Mat f = leds(on, false);
        const int k = static_cast<int>(t / 5000) % 20;  // 5 ms frames, 20 positions each way
        const int x = 70 + 2 * (k < 10 ? k : 20 - k);
        cv::rectangle(f, cv::Point(x, 30), cv::Point(x + 9, 99), cv::Scalar(200), cv::FILLED);
        return f;
    };
    dvs_spec plain = quiet();
    plain.window_us = 100000;
    dvs_spec filtered = plain;
    filtered.blink_hz = 50;
    dvs_emulator all{plain}, led{filtered};
    for (tick t = 0; t <= 1000000; t += 5000) all.process(frame(t), t), led.process(frame(t), t);
    const double led_column = 2 * 32.5 / 128 - 1;
    // every edge counts without the filter: the centroid lies between the LED and the bar
    EXPECT_GT(all.ratios().centroid_x, led_column + 0.3);
    // with it, only the LED's pixels, once per period: about its 200 pixels × 5 periods in 100 ms
    EXPECT_NEAR(led.ratios().centroid_x, led_column, 0.02);
    EXPECT_EQ(led.ratios().n_right, 0u);
    EXPECT_GT(led.ratios().n_left, 500u);
    EXPECT_LT(led.ratios().n_left, all.ratios().n_left);
    // the same LED at 25 Hz is not counted as blinking at 50
    dvs_emulator slow{filtered};
    for (tick t = 0; t <= 1000000; t += 5000) slow.process(leds((t / 20000) % 2 == 0, false), t);
    EXPECT_EQ(slow.ratios().n_left, 0u);
}

TEST(Dvs, the_same_seed_gives_the_same_events_and_another_seed_another_sensor) {
    const auto run = [](std::uint64_t seed, std::vector<float>* thresholds) {
        dvs_spec s;
        s.seed = seed;
        s.leak_rate_hz = 2;  // enough noise to see in ten frames
        s.shot_noise_rate_hz = 2;
        dvs_emulator dvs{s};
        if (thresholds) thresholds->assign(dvs.threshold_on().begin(), dvs.threshold_on().end());
        return run_edge(dvs, 10, 10000);
    };
    std::vector<float> ta, tb, tc;
    const auto a = run(7, &ta), b = run(7, &tb), c = run(8, &tc);
    EXPECT_EQ(a, b);
    EXPECT_EQ(ta, tb);
    EXPECT_NE(ta, tc);
    EXPECT_NE(a, c);
    // the mismatch has the asked-for spread
    double sum = 0, sum2 = 0;
    for (float v : ta) {
        sum += v;
        sum2 += static_cast<double>(v) * v;
    }
    const double mean = sum / static_cast<double>(ta.size()), sd = std::sqrt(sum2 / static_cast<double>(ta.size()) - mean * mean);
    EXPECT_NEAR(mean, 0.2, 0.002);
    EXPECT_NEAR(sd, 0.03, 0.002);
}

TEST(Dvs, leak_and_shot_noise_come_at_their_rates) {
    dvs_spec s;
    s.leak_rate_hz = 1;
    s.shot_noise_rate_hz = 2;
    dvs_emulator dvs{s};
    std::vector<dvs_event> all;
    for (int k = 0; k <= 100; ++k) dvs.process(uniform(100), k * 10000, all);  // 1 s of a still scene
    std::size_t on = 0, off = 0;
    for (const auto& e : all) (e.p > 0 ? on : off)++;
    const double pixels = 128 * 128;
    // ON: leak (1 Hz) and half the shot noise (1 Hz); OFF: the other half (1 Hz); sd ≈ 0.6 %
    EXPECT_NEAR(static_cast<double>(on), 2 * pixels, 0.04 * 2 * pixels);
    EXPECT_NEAR(static_cast<double>(off), pixels, 0.04 * pixels);
    for (std::size_t i = 1; i < all.size(); ++i) ASSERT_LE(all[i - 1].t_us, all[i].t_us);
}

TEST(Dvs, frames_of_any_size_and_colour_are_brought_to_the_sensor) {
    dvs_emulator dvs{quiet()};
    dvs.process(neuroloop::test::disk({320, 240}, {100, 100}, 20, {0, 0, 0}, {40, 40, 40}), 0);
    const auto events = dvs.process(neuroloop::test::disk({320, 240}, {100, 100}, 20, {255, 255, 255}, {40, 40, 40}), 1000);
    ASSERT_FALSE(events.empty());
    for (const auto& e : events) {
        EXPECT_LT(e.x, 128);
        EXPECT_LT(e.y, 128);
        EXPECT_EQ(e.p, 1);
    }
    EXPECT_THROW(dvs.process(uniform(40), 500), std::invalid_argument);  // time went back
}

TEST(Dvs, a_bad_spec_names_its_key) {
    dvs_spec s;
    s.threshold_on = 0;
    s.loc = {"scenes/snake_headturn.yaml", 30, 7};
    try {
        dvs_emulator dvs{s};
        FAIL() << "a zero threshold was accepted";
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("scenes/snake_headturn.yaml:30:7: dvs.threshold_on"), std::string::npos) << e.what();
    }
}

TEST(Dvs, frames_are_resampled_to_the_sensor_by_area) {
    // the references after one frame are the log of the resampled frame, which when shrinking is
    // OpenCV's area average within a grey level
    for (const cv::Size from : {cv::Size(256, 256), cv::Size(320, 240), cv::Size(100, 90)}) {
        cv::Mat f(from, CV_8UC1);
        cv::randu(f, 0, 256);
        cv::GaussianBlur(f, f, {5, 5}, 1.5);
        cv::Mat expected;
        cv::resize(f, expected, sensor, 0, 0, from.width > sensor.width ? cv::INTER_AREA : cv::INTER_LINEAR);
        dvs_emulator dvs{quiet()};
        dvs.process(f, 0);
        int worst = 0;
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 128; ++x) {
                const float r = dvs.reference()[static_cast<std::size_t>(y * 128 + x)];
                int level = 0;
                while (level < 255 && dvs.log_intensity(static_cast<std::uint8_t>(level)) < r) ++level;
                worst = std::max(worst, std::abs(level - expected.at<std::uint8_t>(y, x)));
            }
        EXPECT_LE(worst, from.width < sensor.width ? 8 : 1) << from;  // enlarging: box blend against bilinear
    }
}
