// libFuzzer target: reading a session folder back. The input is written as session.json of a scratch session
// folder (readSessionInfo, recordedSensor) and as its events.csv (readSessionEvents). Whatever the bytes: no
// crash, no hang; a refusal has one line; a recorded noise model that is accepted has finite, non-negative
// terms; every event read is complete (a one-line message) and every skipped row is named.
#include "core/recording/session_reader.h"

#include <QDir>
#include <QFile>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace {

const QString& scratchDir() {
    static const QString d = [] {
        const QString p = QStringLiteral("/tmp/fuzz_session_%1").arg(::getpid());
        QDir().mkpath(p);
        return p;
    }();
    return d;
}

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz_session: %s\n", what);
    __builtin_trap();
}

void write(const QString& name, const std::uint8_t* data, std::size_t size) {
    QFile f(QDir(scratchDir()).filePath(name));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        broken("cannot write the scratch file");
    f.write(reinterpret_cast<const char*>(data), static_cast<qint64>(size));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace northseek::recording;
    write(QStringLiteral("session.json"), data, size);
    write(QStringLiteral("events.csv"), data, size);

    SessionInfo info;
    QString error;
    if (!readSessionInfo(scratchDir(), &info, &error)) {
        if (error.isEmpty() || error.contains(QLatin1Char('\n')))
            broken("session.json refused without exactly one line of message");
    } else {
        if (info.complete != (!info.state.isEmpty() && info.state != QLatin1String("running")))
            broken("complete disagrees with state");
        if (const auto s = recordedSensor(info.json)) {
            const northseek::NoiseModel& n = s->noise;
            for (double v : {n.quantization_deg, n.arw_deg_per_sqrt_h, n.bias_instability_deg_per_h,
                             n.rrw_deg_per_h_per_sqrt_h, n.rate_ramp_deg_per_h2})
                if (!(std::isfinite(v) && v >= 0.0))
                    broken("a recorded noise model with a non-finite or negative term");
        }
    }

    QVector<northseek::stream::Event> events;
    QStringList skipped;
    error.clear();
    if (!readSessionEvents(scratchDir(), &events, &error, &skipped)) {
        if (error.isEmpty() || error.contains(QLatin1Char('\n')))
            broken("events.csv refused without exactly one line of message");
        return 0;
    }
    for (const auto& e : events)
        if (e.message.contains(QLatin1Char('\n')))
            broken("an event message of more than one line");
    for (const QString& s : skipped)
        if (s.isEmpty() || s.contains(QLatin1Char('\n')))
            broken("a skipped row described in other than one line");
    // Each event and each skipped row is one complete line of the input, so together they cannot outnumber
    // the newlines.
    qsizetype newlines = 0;
    for (std::size_t i = 0; i < size; ++i)
        newlines += data[i] == '\n';
    if (events.size() + skipped.size() > newlines)
        broken("more events and skipped rows than complete lines");
    return 0;
}
