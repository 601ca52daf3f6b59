// Experiment engine throughput: formatting samples.csv rows, the writer thread end to end, and the
// sequencer's marking of a stream (what a 1 kHz gyro at 200x acceleration asks of it: 200,000 samples/s).
#include "core/experiment/sequencer.h"
#include "core/recording/session_writer.h"

#include <QJsonObject>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

QVector<northseek::Sample> syntheticBatch(int n, double t0) {
    QVector<northseek::Sample> b(n);
    for (int i = 0; i < n; ++i) {
        b[i].t_s = t0 + 1e-3 * i;
        b[i].rate_dps = 0.0036 * std::cos(1e-3 * i) + 1e-5 * (i % 13);
        b[i].table_deg = 90.0;
        b[i].temp_c = 25.0 + 1e-3 * (i % 7);
        b[i].phase = northseek::Phase::Dwell;
        b[i].position = 3;
    }
    return b;
}

void BM_AppendSampleRow(benchmark::State& state) {
    const QVector<northseek::Sample> batch = syntheticBatch(1000, 0.0);
    QByteArray out;
    for (auto _ : state) {
        out.clear();
        for (const auto& s : batch) {
            northseek::recording::appendSampleRow(out, s);
            out.append('\n');
        }
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * batch.size());
    state.SetBytesProcessed(state.iterations() * out.size());
}
BENCHMARK(BM_AppendSampleRow);

// Queue 100,000 samples in 33-sample batches (a 30 Hz driver), then close: everything formatted and on disk.
void BM_SessionWriterEndToEnd(benchmark::State& state) {
    const QVector<northseek::Sample> batch = syntheticBatch(33, 0.0);
    for (auto _ : state) {
        QTemporaryDir tmp;
        northseek::recording::SessionWriter w;
        QString error;
        w.open(tmp.filePath("s"), QJsonObject{{"state", "running"}}, {{"latitude_deg", "29.5"}}, &error);
        for (int i = 0; i < 100000 / 33; ++i)
            w.append(batch);
        w.close();
    }
    state.SetItemsProcessed(state.iterations() * (100000 / 33) * 33);
}
BENCHMARK(BM_SessionWriterEndToEnd)->Unit(benchmark::kMillisecond);

// The sequencer marking a dwell stream (one very long dwell, so no transitions).
void BM_SequencerMarking(benchmark::State& state) {
    northseek::experiment::Plan plan;
    plan.scheme = northseek::experiment::Scheme::Positions;
    plan.positions_deg = {0, 180};
    plan.dwell_s = 1e6;
    northseek::experiment::Sequencer seq(plan);
    seq.start();
    seq.devicesConnected();
    seq.moveFinished(0.0);
    double t = 0.0;
    qint64 n = 0;
    for (auto _ : state) {
        seq.addSamples(syntheticBatch(1000, t));
        t += 1.0;
        n += 1000;
    }
    state.SetItemsProcessed(n);
}
BENCHMARK(BM_SequencerMarking)->Iterations(500); // it keeps every dwell sample: bound the memory

} // namespace
