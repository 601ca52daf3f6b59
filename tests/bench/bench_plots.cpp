// Redraw cost of the rate-vs-time plot against the number of stored samples: with the min/max pyramid it
// should depend on the plot's width, not on the data (10 k ... 25 M samples = 7 h at 1 kHz).
//   northseek-bench --benchmark_filter='Plot|Pyramid'
#include "core/stream/sample.h"
#include "widgets/plots/minmax_pyramid.h"
#include "widgets/plots/rate_time_plot.h"

#include <QApplication>
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

namespace {

QApplication& app() {
    static int argc = 1;
    static char arg0[] = "northseek-bench";
    static char* argv[] = {arg0, nullptr};
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static QApplication* a = qobject_cast<QApplication*>(QCoreApplication::instance())
                                 ? qobject_cast<QApplication*>(QCoreApplication::instance())
                                 : new QApplication(argc, argv);
    return *a;
}

// A 36-position run: dwells with Earth rate + white noise, moves in between, at 1 kHz.
std::vector<northseek::Sample> makeRun(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.06);
    std::vector<northseek::Sample> s(n);
    const std::size_t perPosition = std::max<std::size_t>(n / 36, 1);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = i / perPosition;
        const std::size_t j = i % perPosition;
        s[i].t_s = static_cast<double>(i) * 1e-3;
        const bool moving = j < perPosition / 20;
        s[i].table_deg = 10.0 * static_cast<double>(k % 36);
        s[i].phase = moving ? northseek::Phase::Move : northseek::Phase::Dwell;
        s[i].rate_dps = (moving ? 5.0 : 3.6e-3 * std::cos(s[i].table_deg * 0.0174533)) + noise(rng);
        s[i].position = static_cast<int>(k);
        s[i].seq = i;
    }
    return s;
}

// One plot per size, filled once (filling 25 M samples takes seconds; it is not what is measured here).
northseek::widgets::RateTimePlot& plotWith(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<northseek::widgets::RateTimePlot>> plots;
    auto& p = plots[n];
    if (!p) {
        app();
        p = std::make_unique<northseek::widgets::RateTimePlot>();
        p->resize(1600, 500);
        const std::size_t batch = 1000000;
        for (std::size_t done = 0; done < n; done += batch) {
            std::vector<northseek::Sample> s =
                makeRun(std::min(batch, n - done), static_cast<unsigned>(done));
            for (std::size_t i = 0; i < s.size(); ++i)
                s[i].t_s = static_cast<double>(done + i) * 1e-3;
            std::vector<double> filtered(s.size());
            for (std::size_t i = 0; i < s.size(); ++i)
                filtered[i] = s[i].rate_dps * 0.05;
            p->appendSamples(s, filtered);
        }
    }
    return *p;
}

// Full view: decimate 3 traces (raw, filtered, angle) to the 1600-px width, then replot.
void BM_PlotRedrawAll(benchmark::State& state) {
    auto& plot = plotWith(static_cast<std::size_t>(state.range(0)));
    plot.showAll();
    for (auto _ : state)
        plot.replotNow();
    state.counters["samples"] = static_cast<double>(plot.sampleCount());
    state.counters["drawn_points"] = static_cast<double>(plot.drawnPointCount());
}
BENCHMARK(BM_PlotRedrawAll)->Arg(10000)->Arg(2500000)->Arg(25000000)->Unit(benchmark::kMillisecond);

// Zoom/pan: each iteration shows a different 10 % window, so every redraw re-decimates.
void BM_PlotRedrawZoomPan(benchmark::State& state) {
    auto& plot = plotWith(static_cast<std::size_t>(state.range(0)));
    const double t1 = plot.lastTimeS();
    int step = 0;
    for (auto _ : state) {
        const double a = t1 * 0.9 * ((step++ % 17) / 17.0);
        plot.setVisibleTimeRange(a, a + 0.1 * t1);
        plot.replotNow();
    }
    state.counters["drawn_points"] = static_cast<double>(plot.drawnPointCount());
    plot.showAll();
}
BENCHMARK(BM_PlotRedrawZoomPan)->Arg(10000)->Arg(2500000)->Arg(25000000)->Unit(benchmark::kMillisecond);

// Live append of a 1 kHz stream in 33-ms batches (what the GUI receives per refresh tick).
void BM_PlotAppendBatch(benchmark::State& state) {
    app();
    northseek::widgets::RateTimePlot plot;
    std::vector<northseek::Sample> batch = makeRun(33, 1);
    double t = 0;
    for (auto _ : state) {
        for (auto& s : batch)
            s.t_s = (t += 1e-3);
        plot.appendSamples(batch);
    }
    state.SetItemsProcessed(state.iterations() * 33);
}
BENCHMARK(BM_PlotAppendBatch);

// The pyramid alone: one min/max pair per column of a 1600-px plot over everything stored.
void BM_PyramidDecimate(benchmark::State& state) {
    static std::map<long, std::unique_ptr<northseek::widgets::MinMaxPyramid>> cache;
    auto& p = cache[state.range(0)];
    if (!p) {
        p = std::make_unique<northseek::widgets::MinMaxPyramid>(1);
        std::mt19937 rng(3);
        std::normal_distribution<double> g(0.0, 1.0);
        for (long i = 0; i < state.range(0); ++i)
            p->append(static_cast<double>(i) * 1e-3, g(rng));
    }
    std::vector<double> k, v;
    for (auto _ : state) {
        p->decimate(0, p->firstTime(), p->lastTime(), 1600, k, v);
        benchmark::DoNotOptimize(v.data());
    }
}
BENCHMARK(BM_PyramidDecimate)->Arg(10000)->Arg(2500000)->Arg(25000000)->Unit(benchmark::kMicrosecond);

} // namespace
