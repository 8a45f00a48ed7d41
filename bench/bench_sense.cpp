// Micro-benchmarks of the sense module: the Gabor bank on 160×160 along each filtering path, the
// DVS emulator at 128×128 against a bare per-pixel loop, and the colour-blob filter at 320×240.
// OpenCV runs single-threaded here, as it would beside the engine's own workers.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "app/sensing_reference.hpp"
#include "neuroloop/sense/colour_blob.hpp"
#include "neuroloop/sense/dvs_emulator.hpp"
#include "neuroloop/sense/gabor_bank.hpp"

namespace {

using namespace neuroloop;

// OpenCV single-threaded for the length of one benchmark, restored afterwards
struct opencv_single_threaded {
    int saved = cv::getNumThreads();
    opencv_single_threaded() { cv::setNumThreads(1); }
    ~opencv_single_threaded() { cv::setNumThreads(saved); }
};

// a white bar 6 px wide sweeping right and back across a 160×160 frame, 2 px a frame
std::vector<cv::Mat> gabor_frames() {
    std::vector<cv::Mat> frames;
    for (int k = 0; k < 64; ++k) {
        const int x = 20 + 2 * (k < 32 ? k : 63 - k);
        cv::Mat f(160, 160, CV_8UC1, cv::Scalar(0));
        cv::rectangle(f, cv::Point(x, 20), cv::Point(x + 5, 139), cv::Scalar(255), cv::FILLED);
        frames.push_back(f);
    }
    return frames;
}

// arg: gabor_filter_path (0 separable, 1 filter2D direct, 2 filter2D as OpenCV chooses: DFT)
void gabor_bank_160(benchmark::State& st) {
    const opencv_single_threaded one_thread;
    sense::gabor_spec spec;
    spec.path = static_cast<sense::gabor_filter_path>(st.range(0));
    sense::gabor_bank bank(spec);
    const auto frames = gabor_frames();
    for (const auto& f : frames) bank.process(f);  // warm up
    std::size_t k = 0;
    for (auto _ : st) {
        bank.process(frames[k++ % frames.size()]);
        benchmark::DoNotOptimize(bank.probabilities().data());
    }
    st.counters["frames/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(gabor_bank_160)->Arg(0)->Arg(1)->Arg(2)->ArgName("path")->Unit(benchmark::kMicrosecond)->UseRealTime();

void report(benchmark::State& st, std::size_t events) {
    st.counters["frames/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
    st.counters["events/s"] = benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
    st.counters["events/frame"] = static_cast<double>(events) / static_cast<double>(st.iterations());
}

// args: moving (0 still, 1 sweeping bar)
void dvs_bare_loop_128(benchmark::State& st) {
    const opencv_single_threaded one_thread;
    const auto frames = sensing_reference::dvs_frames(st.range(0) != 0);
    sensing_reference::bare_dvs dvs(frames[0]);
    std::vector<sense::dvs_event> out;
    out.reserve(1 << 16);
    std::size_t k = 0, events = 0;
    for (auto _ : st) {
        out.clear();
        dvs.process(frames[k % frames.size()], static_cast<std::int64_t>(k) * 1000, out);
        ++k;
        events += out.size();
        benchmark::DoNotOptimize(out.data());
    }
    report(st, events);
}
BENCHMARK(dvs_bare_loop_128)->Arg(0)->Arg(1)->ArgName("moving")->UseRealTime();

// args: moving, model (0: the defaults — mismatch, 0.5 ms refractory, leak and shot noise;
// 1: mismatch and interpolation only, so the same crossings as the bare loop are reported)
void dvs_emulator_128(benchmark::State& st) {
    const opencv_single_threaded one_thread;
    const auto frames = sensing_reference::dvs_frames(st.range(0) != 0);
    sense::dvs_spec spec;
    if (st.range(1) == 1) {
        spec.refractory_us = 0;
        spec.leak_rate_hz = spec.shot_noise_rate_hz = 0;
    }
    sense::dvs_emulator dvs(spec);
    std::vector<sense::dvs_event> out;
    out.reserve(1 << 16);
    std::size_t k = 0, events = 0;
    for (; k < frames.size(); ++k) dvs.process(frames[k], static_cast<core::tick>(k) * 1000, out);  // warm up
    for (auto _ : st) {
        out.clear();
        dvs.process(frames[k % frames.size()], static_cast<core::tick>(k) * 1000, out);
        ++k;
        events += out.size();
        benchmark::DoNotOptimize(out.data());
    }
    report(st, events);
}
BENCHMARK(dvs_emulator_128)->Args({0, 0})->Args({1, 0})->Args({1, 1})->ArgNames({"moving", "model"})->UseRealTime();

// a green ball moving across a blue screen, 320×240
void colour_blob_320x240(benchmark::State& st) {
    const opencv_single_threaded one_thread;
    sense::colour_blob_spec spec;
    spec.largest_blob = st.range(0) != 0;
    sense::colour_blob blob(spec);
    std::vector<cv::Mat> frames;
    for (int k = 0; k < 32; ++k) {
        cv::Mat f(240, 320, CV_8UC3, cv::Scalar(200, 60, 30));
        cv::circle(f, cv::Point(80 + 5 * k, 120), 20, cv::Scalar(40, 220, 40), cv::FILLED);
        frames.push_back(f);
    }
    std::size_t k = 0;
    for (auto _ : st) benchmark::DoNotOptimize(blob.detect(frames[k++ % frames.size()]));
    st.counters["frames/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(colour_blob_320x240)->Arg(0)->Arg(1)->ArgName("largest_blob")->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
