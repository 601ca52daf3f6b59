// Helper process for tst_session's kill -9 test: records a synthetic 1 kHz stream in real time through the
// SessionWriter and prints, after each batch it has handed over, "seq t_s\n" of its last sample (unbuffered),
// so the parent knows what had been recorded when it killed us. Usage: session_writer_child DIR
#include "core/recording/session_writer.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QJsonObject>
#include <QThread>

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: session_writer_child DIR\n");
        return 2;
    }
    northseek::recording::SessionWriter w;
    QString error;
    QJsonObject session{{"state", "running"}, {"latitude_deg", 29.5}};
    if (!w.open(QString::fromLocal8Bit(argv[1]), session, {{"latitude_deg", "29.5"}}, &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 3;
    }
    QElapsedTimer clock;
    clock.start();
    std::uint64_t seq = 0;
    for (;;) {                                     // until killed
        const qint64 dueSamples = clock.elapsed(); // 1 kHz: one sample per elapsed ms
        QVector<northseek::Sample> batch;
        while (static_cast<qint64>(seq) < dueSamples) {
            northseek::Sample s;
            s.seq = seq;
            s.t_s = static_cast<double>(seq) * 1e-3;
            s.rate_dps =
                0.0036 * std::cos(0.001 * static_cast<double>(seq)) + 1e-7 * static_cast<double>(seq % 97);
            s.table_deg = static_cast<double>((seq / 1000) % 4) * 90.0;
            s.temp_c = 25.0 + 1e-4 * static_cast<double>(seq % 1000);
            s.phase = northseek::Phase::Dwell;
            s.position = static_cast<int>(seq / 1000);
            batch.append(s);
            ++seq;
        }
        if (!batch.isEmpty()) {
            w.append(batch);
            northseek::stream::Event e;
            e.t_s = batch.last().t_s;
            e.host_ms = QDateTime::currentMSecsSinceEpoch();
            e.kind = northseek::stream::EventKind::Info;
            e.message = QStringLiteral("batch, with a comma and \"quotes\"");
            w.append(e);
            std::printf("%llu %.17g\n", static_cast<unsigned long long>(batch.last().seq), batch.last().t_s);
            std::fflush(stdout);
        }
        QThread::msleep(10);
    }
}
