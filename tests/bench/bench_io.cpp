// Device layer throughput: codec speed, and end-to-end streams from the simulated bench over real ptys
// through the threaded drivers, counting every line the bench sent against every reading delivered.
// "gui_load" keeps the receiving (GUI) thread busy 25 ms out of every 33 ms, like a heavy replot, to show the
// worker thread keeps up.
#include "core/io/codecs/gyr.h"
#include "core/io/codecs/line_framer.h"
#include "core/io/codecs/vectornav.h"
#include "core/io/devices.h"
#include "core/io/emulators/simulated_bench.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>
#include <benchmark/benchmark.h>
#include <mutex>
#include <vector>

using namespace northseek;

namespace {

QCoreApplication& app() {
    static int argc = 1;
    static char arg0[] = "northseek-bench";
    static char* argv[] = {arg0, nullptr};
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static QCoreApplication* a =
        QCoreApplication::instance() ? QCoreApplication::instance() : new QApplication(argc, argv);
    return *a;
}

std::string gyrLine(std::uint32_t t) {
    codecs::GyrFrame f;
    f.t_us = t;
    f.rate_dps[0] = 0.00362;
    f.temp_c = 25.31;
    return codecs::encodeGyr(f);
}

void BM_DecodeGyrLine(benchmark::State& state) {
    const std::string line = gyrLine(123456);
    for (auto _ : state) {
        auto d = codecs::decodeGyr(line);
        benchmark::DoNotOptimize(d);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeGyrLine);

void BM_DecodeVnYmr(benchmark::State& state) {
    const std::string line =
        "$VNYMR,+006.380,+000.023,-001.953,+1.0640,-0.2531,+3.0614,+00.005,+00.344,-09.758,"
        "-0.001222,-0.000450,-0.001218*67";
    for (auto _ : state) {
        auto s = codecs::decodeVn(line);
        auto y = codecs::parseVnYmr(*s.value);
        benchmark::DoNotOptimize(y);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeVnYmr);

// Framing + decoding a 1000-line $GYR stream read in 256-byte chunks (what the driver does per readyRead).
void BM_FrameAndDecodeGyrStream(benchmark::State& state) {
    std::string bytes;
    for (std::uint32_t i = 0; i < 1000; ++i)
        bytes += gyrLine(i * 1000u);
    for (auto _ : state) {
        codecs::LineFramer framer;
        std::size_t good = 0;
        for (std::size_t pos = 0; pos < bytes.size(); pos += 256)
            framer.feed(std::string_view(bytes).substr(pos, 256), [&](std::string_view l) {
                codecs::forEachSentence(l, [&](std::string_view s) { good += codecs::decodeGyr(s).ok(); });
            });
        benchmark::DoNotOptimize(good);
    }
    state.SetItemsProcessed(state.iterations() * 1000);
    state.SetBytesProcessed(state.iterations() * std::int64_t(bytes.size()));
}
BENCHMARK(BM_FrameAndDecodeGyrStream);

struct StreamResult {
    std::uint64_t sent = 0, received = 0, bad = 0, gaps = 0;
    double wall_s = 0, sim_s = 0;
    int maxBatch = 0;
};

// Streams `simSeconds` of the bench's gyro (protocol, rate, accel) into a GyroSource and accounts for each
// line.
StreamResult streamFromBench(const QString& protocol, double rateHz, double accel, double simSeconds,
                             bool guiLoad) {
    app();
    StreamResult res;
    QTemporaryDir dir;
    std::mutex m;
    std::vector<double> sentTimes;
    sentTimes.reserve(std::size_t(simSeconds * rateHz * 1.2) + 1000);
    emulators::SimulatedBench::Options o;
    o.gyroProtocol = protocol;
    o.sensor = *sensorPreset("scc1300");
    o.sensor.rate_hz = rateHz;
    o.rateHz = protocol == QLatin1String("gyr") ? rateHz : 0.0;
    o.accel = accel;
    o.durationS = simSeconds;
    o.linkDir = dir.path();
    o.onSample = [&](const emulators::BenchSample& s) {
        if (s.sent) {
            std::lock_guard<std::mutex> lock(m);
            sentTimes.push_back(s.t_s);
        }
    };
    emulators::SimulatedBench bench(o);
    QString err;
    if (!bench.start(&err))
        qFatal("bench: %s", qPrintable(err));
    io::GyroSettings gs;
    gs.rateHz = rateHz;
    auto gyro = io::makeGyroSource(protocol, dir.filePath(QStringLiteral("gyro")), gs, &err);
    QVector<io::GyroReading> got;
    got.reserve(int(simSeconds * rateHz) + 1000);
    QObject ctx;
    QObject::connect(gyro.get(), &io::GyroSource::readingsReady, &ctx,
                     [&](const QVector<io::GyroReading>& r) {
                         got += r;
                         res.maxBatch = std::max(res.maxBatch, int(r.size()));
                     });
    bool finished = false;
    QObject::connect(&bench, &emulators::SimulatedBench::finished, &ctx, [&] { finished = true; });
    QTimer load;
    if (guiLoad) {
        QObject::connect(&load, &QTimer::timeout, &ctx, [] {
            QElapsedTimer busy;
            busy.start();
            while (busy.elapsed() < 25) {
            }
        });
        load.start(33);
    }
    QElapsedTimer wall;
    wall.start();
    gyro->start();
    while (!finished && wall.elapsed() < qint64(simSeconds / accel * 1000.0 * 3 + 10000))
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    // Drain what is still in flight.
    qsizetype last = -1;
    QElapsedTimer quiet;
    quiet.start();
    while (quiet.elapsed() < 500) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (got.size() != last) {
            last = got.size();
            quiet.start();
        }
    }
    load.stop();
    res.wall_s = wall.elapsed() / 1000.0;
    res.sim_s = bench.simulatedTimeS();
    const auto c = gyro->counters();
    res.bad = c.bad;
    res.gaps = c.gaps;
    res.received = std::uint64_t(got.size());
    std::lock_guard<std::mutex> lock(m);
    if (protocol == QLatin1String("gyr")) {
        // Device time is the bench's time (to the microsecond): count what was sent within the received span.
        const double t0 = got.isEmpty() ? 0 : got.front().t_s - 5e-7,
                     t1 = got.isEmpty() ? 0 : got.back().t_s + 5e-7;
        for (double t : sentTimes)
            res.sent += (t >= t0 && t <= t1);
    } else {
        // VectorNav lines carry no time: count what was sent since output resumed at the configured rate
        // (before that the device streamed at its power-up 40 Hz, which the driver discards while it
        // configures): the trailing run of samples spaced 1/rate apart.
        std::size_t start = sentTimes.size();
        while (start > 1 && sentTimes[start - 1] - sentTimes[start - 2] < 1.5 / rateHz)
            --start;
        res.sent = sentTimes.size() - (start > 0 ? start - 1 : 0);
    }
    return res;
}

void report(benchmark::State& state, const StreamResult& r) {
    state.counters["sent"] = double(r.sent);
    state.counters["received"] = double(r.received);
    state.counters["lost"] = double(r.sent > r.received ? r.sent - r.received : 0);
    state.counters["bad"] = double(r.bad);
    state.counters["gaps"] = double(r.gaps);
    state.counters["lines_per_s"] = double(r.received) / r.wall_s;
    state.counters["max_batch"] = r.maxBatch;
}

void BM_GyrStream1kHz(benchmark::State& state) {
    for (auto _ : state)
        report(state, streamFromBench(QStringLiteral("gyr"), 1000.0, 1.0, 10.0, state.range(0) != 0));
}
BENCHMARK(BM_GyrStream1kHz)
    ->ArgName("gui_load")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_VectorNavStream200Hz(benchmark::State& state) {
    for (auto _ : state)
        report(state, streamFromBench(QStringLiteral("vectornav"), 200.0, 1.0, 10.0, state.range(0) != 0));
}
BENCHMARK(BM_VectorNavStream200Hz)
    ->ArgName("gui_load")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Headroom: the bench at 20x real time (20,000 $GYR lines per second of wall time).
void BM_GyrStreamAccelerated(benchmark::State& state) {
    for (auto _ : state)
        report(state, streamFromBench(QStringLiteral("gyr"), 1000.0, 20.0, 100.0, false));
}
BENCHMARK(BM_GyrStreamAccelerated)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
