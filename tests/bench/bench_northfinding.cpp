// North finding: analysis of a 2-hour 100 Hz run (720 k samples) and the live Kalman update cost per sample.
#include "core/math/filter/heading_kalman.h"
#include "core/math/noise/random.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/northfinding/planner.h"
#include "tests/math/northfinding/sim_helpers.h"

#include <benchmark/benchmark.h>

namespace {

using namespace northseek;

// 36 positions x 200 s (5 s settle + 195 s dwell) at 100 Hz, white noise: 720,000 samples.
const std::vector<Sample>& twoHourRun() {
    static const std::vector<Sample> samples = [] {
        const double a = units::horizontalEarthRateDegPerS(29.5);
        const double sigma = units::degPerSqrtHToDegPerSqrtS(0.45) * 10.0;
        noise::Random rng(1);
        auto rate = [&](double, double th) {
            return a * std::cos(units::degToRad(70.0 + th)) + 0.01 + sigma * rng.gaussian();
        };
        return nstest::stepPlanSamples(nstest::sweepAngles(36, 1), 5.0, 195.0, 100.0, rate);
    }();
    return samples;
}

const std::vector<Sample>& twoHourRotation() {
    static const std::vector<Sample> samples = [] {
        const double a = units::horizontalEarthRateDegPerS(29.5);
        const double sigma = units::degPerSqrtHToDegPerSqrtS(0.45) * 10.0;
        noise::Random rng(2);
        auto rate = [&](double, double th) {
            return a * std::cos(units::degToRad(70.0 + th)) + 0.01 + sigma * rng.gaussian();
        };
        return nstest::continuousSamples(6.0, 7200.0, 100.0, rate);
    }();
    return samples;
}

void BM_AnalyzeFit720k(benchmark::State& state) {
    const auto& s = twoHourRun();
    northfinding::FitOptions o;
    o.latitude_deg = 29.5;
    for (auto _ : state)
        benchmark::DoNotOptimize(northfinding::estimateFit(s, o));
    state.SetItemsProcessed(state.iterations() * static_cast<long>(s.size()));
}
BENCHMARK(BM_AnalyzeFit720k)->Unit(benchmark::kMillisecond);

void BM_AnalyzeFitGls720k(benchmark::State& state) {
    const auto& s = twoHourRun();
    northfinding::FitOptions o;
    o.latitude_deg = 29.5;
    NoiseModel nm;
    nm.arw_deg_per_sqrt_h = 0.45;
    nm.bias_instability_deg_per_h = 1.0;
    o.noise = nm;
    for (auto _ : state)
        benchmark::DoNotOptimize(northfinding::estimateFit(s, o));
    state.SetItemsProcessed(state.iterations() * static_cast<long>(s.size()));
}
BENCHMARK(BM_AnalyzeFitGls720k)->Unit(benchmark::kMillisecond);

void BM_AnalyzeContinuous720k(benchmark::State& state) {
    const auto& s = twoHourRotation();
    northfinding::ContinuousOptions o;
    o.latitude_deg = 29.5;
    for (auto _ : state)
        benchmark::DoNotOptimize(northfinding::estimateContinuous(s, o));
    state.SetItemsProcessed(state.iterations() * static_cast<long>(s.size()));
}
BENCHMARK(BM_AnalyzeContinuous720k)->Unit(benchmark::kMillisecond);

void BM_KalmanSmooth720k(benchmark::State& state) {
    const auto& s = twoHourRun();
    filter::HeadingKalman::Options o;
    o.latitude_deg = 29.5;
    o.noise.arw_deg_per_sqrt_h = 0.45;
    o.noise.bias_instability_deg_per_h = 1.0;
    const auto mask = northfinding::dwellMask(s);
    for (auto _ : state)
        benchmark::DoNotOptimize(filter::HeadingKalman::smooth(s, o, 1.0, &mask));
    state.SetItemsProcessed(state.iterations() * static_cast<long>(s.size()));
}
BENCHMARK(BM_KalmanSmooth720k)->Unit(benchmark::kMillisecond);

// Live cost per sample: range(0) Gauss-Markov states (0: white + bias only, 3 states; 4: 7 states).
void BM_KalmanUpdatePerSample(benchmark::State& state) {
    const auto& s = twoHourRun();
    filter::HeadingKalman::Options o;
    o.latitude_deg = 29.5;
    o.noise.arw_deg_per_sqrt_h = 0.45;
    o.noise.bias_instability_deg_per_h = state.range(0) > 0 ? 1.0 : 0.0;
    o.gauss_markov_states = static_cast<int>(state.range(0));
    filter::HeadingKalman kf(o);
    size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(kf.update(s[i]));
        if (++i == s.size()) {
            i = 0;
            state.PauseTiming();
            kf = filter::HeadingKalman(o);
            state.ResumeTiming();
        }
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KalmanUpdatePerSample)->Arg(0)->Arg(4);

void BM_KalmanCurrent(benchmark::State& state) {
    const auto& s = twoHourRun();
    filter::HeadingKalman::Options o;
    o.noise.arw_deg_per_sqrt_h = 0.45;
    filter::HeadingKalman kf(o);
    for (size_t i = 0; i < 100000; ++i)
        kf.update(s[i]);
    for (auto _ : state)
        benchmark::DoNotOptimize(kf.current());
}
BENCHMARK(BM_KalmanCurrent);

void BM_PlanRecommend(benchmark::State& state) {
    northfinding::PlanRequest r;
    r.noise.arw_deg_per_sqrt_h = 0.45;
    r.noise.bias_instability_deg_per_h = 1.0;
    r.latitude_deg = 29.5;
    r.target_deg = 2.0;
    for (auto _ : state)
        benchmark::DoNotOptimize(northfinding::recommend(r));
}
BENCHMARK(BM_PlanRecommend)->Unit(benchmark::kMillisecond);

} // namespace
