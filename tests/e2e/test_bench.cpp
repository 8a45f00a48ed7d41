// `neuroloop bench` on a tiny COBA entry: the ratio fields, the per-machine record, and a
// verdict that flags a cost ratio above its baseline and names the entry.
#include <filesystem>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "app/bench_stats.hpp"
#include "neuroloop/core/thread_team.hpp"

using namespace neuroloop::test;
using nlohmann::json;

namespace {

// one entry of 50 ms of COBA. The tolerance is wide (+400 %): beside other tests, one 50 ms run
// and its bare loop were seen to differ 2x between two calls; the verdict's test is 100x off.
std::string write_baseline(const temp_dir& d, const std::string& extra, int scale = 1) {
    json entry = {{"name", "coba_tiny"}, {"scene", source("scenes/coba.yaml")}, {"duration_s", 0.05}, {"threads", 1}, {"scale", scale}};
    if (!extra.empty()) entry.update(json::parse(extra));
    return d.file("baseline.json", json{{"tolerance", 4.0}, {"benchmarks", json::array({entry})}}.dump(2));
}

command_result bench(const temp_dir& d, const std::string& more = "") {
    return run_neuroloop("bench --baseline " + d / "baseline.json" + " --no-sensing --no-pipeline --repeats 1 --json " + d / "out.json" + " " + more);
}

}  // namespace

TEST(bench, fresh_machine_passes_and_starts_its_record) {
    temp_dir d;
    write_baseline(d, "");
    auto r = bench(d);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("no baseline (new machine)"), std::string::npos) << r.output;
    const json out = json::parse(read_file(d / "out.json"));
    const json& e = out["results"][0];
    EXPECT_EQ(e["reference"], "bare brain loop");
    EXPECT_GT(e["cost_ratio"].get<double>(), 0.05);
    EXPECT_LT(e["cost_ratio"].get<double>(), 20.0);
    EXPECT_EQ(e["reference_synaptic_events"], e["synaptic_events"]) << "the bare loop is not the same network";
    for (const char* key : {"cost_ratio_spread", "steps_per_s_spread", "ns_per_neuron_update", "ns_per_synaptic_event"}) EXPECT_TRUE(e.contains(key)) << key;
    EXPECT_FALSE(out["machine_record"].get<bool>());

    r = bench(d, "--update-baseline");
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_TRUE(std::filesystem::exists(d / ("machines/" + out["machine"]["id"].get<std::string>() + ".json"))) << r.output;
    EXPECT_GT(json::parse(read_file(d / "baseline.json"))["benchmarks"][0]["cost_ratio"].get<double>(), 0);

    r = bench(d, "--history " + d / "history.jsonl");
    ASSERT_EQ(r.status, 0) << r.output;
    const json again = json::parse(read_file(d / "out.json"));
    EXPECT_TRUE(again["machine_record"].get<bool>());
    EXPECT_GT(again["results"][0]["machine_steps_per_s"].get<double>(), 0);
    const json line = json::parse(read_file(d / "history.jsonl"));
    EXPECT_FALSE(line["commit"].get<std::string>().empty());
    EXPECT_EQ(line["results"][0]["name"], "coba_tiny");
}

TEST(bench, a_cost_ratio_above_its_baseline_fails_naming_the_entry) {
    temp_dir d;
    write_baseline(d, R"({"cost_ratio": 0.01})");  // as if the engine had been 100 times cheaper
    auto r = bench(d);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("REGRESSION: coba_tiny"), std::string::npos) << r.output;
    write_baseline(d, R"({"cost_ratio": 100})");  // cheaper than the baseline is no regression
    r = bench(d);
    EXPECT_EQ(r.status, 0) << r.output;
}

TEST(bench, a_scaled_brain_keeps_each_neurons_activity) {
    temp_dir d;
    write_baseline(d, "", 4);
    const auto r = bench(d);
    ASSERT_EQ(r.status, 0) << r.output;
    const json four = json::parse(read_file(d / "out.json"));
    write_baseline(d, "", 1);
    ASSERT_EQ(bench(d).status, 0);
    const json one = json::parse(read_file(d / "out.json"));
    // four times the neurons at the same in-degree: about four times the synaptic events
    const double events = four["results"][0]["synaptic_events"].get<double>() / one["results"][0]["synaptic_events"].get<double>();
    EXPECT_GT(events, 3.0);
    EXPECT_LT(events, 5.0);
}

TEST(bench, a_change_counts_only_beyond_tolerance_and_spread) {
    using neuroloop::app::measure;
    using neuroloop::app::regressed;
    const auto m = measure({1.0, 3.0, 2.0});
    EXPECT_DOUBLE_EQ(m.median, 2.0);
    EXPECT_DOUBLE_EQ(m.spread, 1.0);
    EXPECT_DOUBLE_EQ(measure({5.0}).spread, 0.0);
    EXPECT_TRUE(regressed(0.5, 0.3, 0.1));
    EXPECT_FALSE(regressed(0.5, 0.3, 0.6));  // within the noise the runs showed
    EXPECT_FALSE(regressed(0.2, 0.3, 0.0));  // within the tolerance
}

TEST(bench, an_entry_sets_scene_keys_caps_its_repeats_and_may_skip_the_bare_loop) {
    temp_dir d;
    write_baseline(d, "");
    ASSERT_EQ(bench(d).status, 0);
    const json seed_1 = json::parse(read_file(d / "out.json"))["results"][0];
    write_baseline(d, R"({"set": "{seed: 9}", "repeats": 1, "bare_reference": false, "slow": true})");
    const auto r = run_neuroloop("bench --baseline " + d / "baseline.json" + " --no-sensing --no-pipeline --repeats 3 --json " + d / "out.json");
    ASSERT_EQ(r.status, 0) << r.output;
    const json seed_9 = json::parse(read_file(d / "out.json"))["results"][0];
    EXPECT_EQ(seed_9["repeats"], 1);
    EXPECT_EQ(seed_9["reference"], "none");
    // another seed draws another network: the override reached the run
    EXPECT_NE(seed_9["synaptic_events"], seed_1["synaptic_events"]);
    ASSERT_EQ(run_neuroloop("bench --baseline " + d / "baseline.json" + " --quick --no-sensing --no-pipeline --json " + d / "out.json").status, 0);
    EXPECT_TRUE(json::parse(read_file(d / "out.json"))["results"].empty()) << "--quick ran a slow entry";
}

TEST(bench, the_pipeline_table_reports_the_cpu_each_thread_count_used) {
    temp_dir d;
    const json pipeline = {{"duration_s", 0.4}, {"scenes", json::array({json{{"scene", source("scenes/dog_motions.yaml")}}})}};
    d.file("baseline.json", json{{"benchmarks", json::array()}, {"pipeline", pipeline}}.dump(2));
    const auto r = run_neuroloop("bench --baseline " + d / "baseline.json" + " --no-sensing --repeats 1 --json " + d / "out.json");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("work/2 s"), std::string::npos) << r.output;
    const json p = json::parse(read_file(d / "out.json"))["pipeline"].at(0);
    const double wall_1 = 0.4 / p["rtf_video_1"].get<double>(), wall_2 = 0.4 / p["rtf_video_2"].get<double>();
    const double cpu_1 = p["cpu_1"].get<double>(), cpu_2 = p["cpu_2"].get<double>();
    // on one thread the renderer and encoder work while the loop waits: at most about one core's
    // time (the lower bounds are loose, as tests beside this one may take the cores)
    EXPECT_GT(cpu_1, 0.1 * wall_1);
    EXPECT_LT(cpu_1, 1.3 * wall_1);
    // two threads can use at most two cores
    EXPECT_GT(cpu_2, 0.1 * wall_2);
    EXPECT_LT(cpu_2, 2.05 * wall_2);
    // the busiest thread's time is a floor: never above the wall time it is part of
    EXPECT_GT(p["floor_s"].get<double>(), 0.0);
    EXPECT_LE(p["floor_s"].get<double>(), 1.02 * wall_2);
    EXPECT_NEAR(p["work_floor_s"].get<double>(), cpu_2 / static_cast<double>(std::min<std::size_t>(2, neuroloop::core::usable_cores())), 1e-9);
}

// the camera table drives each seed scene's cameras through the rig twice or more, their sensors
// reading the frames as in a trial (a DVS among them, which refuses time going backwards)
TEST(bench, the_camera_table_measures_every_seed_scenes_cameras_beside_bare_osmesa) {
    temp_dir d;
    // the project's baseline: the camera table finds the seed scenes beside it
    const auto r = run_neuroloop("bench --baseline " + source("bench/baseline.json") + " --no-scenes --no-pipeline --repeats 1 --json " + d / "out.json");
    ASSERT_EQ(r.status, 0) << r.output;
    const json cameras = json::parse(read_file(d / "out.json"))["cameras"];
    std::set<std::string> seen;
    for (const auto& c : cameras) {
        seen.insert(c["scene"].get<std::string>());
        EXPECT_GT(c["frames"].get<int>(), 0) << c;
        const double path = c["path_s"].get<double>(), bare = c["bare_s"].get<double>();
        EXPECT_GT(bare, 0) << c;
        // the same frames drawn both ways: the rig's path costs about what bare OSMesa does (wide
        // bounds: tests beside this one share the cores)
        EXPECT_GT(path, 0.3 * bare) << c;
        EXPECT_LT(path, 4 * bare) << c;
    }
    for (const char* s : {"vnr_dog", "snake_pursuit", "snake_headturn", "snake_slither", "snake_pole", "dog_motions"}) EXPECT_TRUE(seen.count(s)) << s << " missing: " << cameras;
}
