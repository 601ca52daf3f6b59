#include "core/recording/session_writer.h"
#include "core/recording/estimate_json.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>

#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace northseek::recording {

namespace {

// Shortest representation that reads back to the same double (std::to_chars, C++17).
void appendDouble(QByteArray& out, double v) {
    if (!std::isfinite(v))
        return; // empty field
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, static_cast<qsizetype>(res.ptr - buf));
}

void appendInt(QByteArray& out, long long v) {
    char buf[24];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, static_cast<qsizetype>(res.ptr - buf));
}

void appendCsvText(QByteArray& out, const QString& text) {
    QByteArray t = text.toUtf8();
    t.replace('\n', ' ').replace('\r', ' ');
    if (t.contains(',') || t.contains('"')) {
        t.replace("\"", "\"\"");
        out.append('"').append(t).append('"');
    } else {
        out.append(t);
    }
}

// Writes the whole buffer; one syscall in the usual case (QFile opened Unbuffered).
bool writeAll(QFile& f, const QByteArray& bytes, QString* error) {
    qint64 done = 0;
    while (done < bytes.size()) {
        const qint64 n = f.write(bytes.constData() + done, bytes.size() - done);
        if (n <= 0) {
            *error = QStringLiteral("%1: %2").arg(QFileInfo(f.fileName()).fileName(), f.errorString());
            return false;
        }
        done += n;
    }
    return true;
}

bool saveJson(const QString& path, const QJsonObject& json, QString* error) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("%1: %2").arg(path, f.errorString());
        return false;
    }
    f.write(QJsonDocument(json).toJson(QJsonDocument::Indented));
    if (!f.commit()) {
        *error = QStringLiteral("%1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace

QJsonObject sensorJson(const QString& name, const QString& spec, const NoiseModel& noise) {
    return QJsonObject{{"name", name}, {"spec", spec}, {"noise", noiseModelToJson(noise)}};
}

void appendSampleRow(QByteArray& out, const Sample& s) {
    appendDouble(out, s.t_s);
    out.append(',');
    appendDouble(out, s.rate_dps);
    out.append(',');
    appendDouble(out, s.table_deg);
    out.append(',');
    appendDouble(out, s.temp_c);
    out.append(',');
    const std::string_view phase = phaseName(s.phase);
    out.append(phase.data(), static_cast<qsizetype>(phase.size()));
    out.append(',');
    if (s.position >= 0)
        appendInt(out, s.position);
}

void appendEventRow(QByteArray& out, const stream::Event& e) {
    appendDouble(out, e.t_s);
    out.append(',');
    out.append(QDateTime::fromMSecsSinceEpoch(e.host_ms, Qt::UTC).toString(Qt::ISODateWithMs).toUtf8());
    out.append(',');
    appendCsvText(out, stream::eventKindName(e.kind));
    out.append(',');
    if (e.position >= 0)
        appendInt(out, e.position);
    out.append(',');
    appendCsvText(out, e.message);
}

struct SessionWriter::Impl {
    QString dir;
    QFile samples, events;
    std::thread thread;

    mutable std::mutex mutex;
    std::condition_variable wake;
    bool stopping = false;
    std::vector<Sample> pendingSamples;
    std::vector<stream::Event> pendingEvents;
    std::optional<QJsonObject> pendingSession;
    QString firstError;
    SessionWriterStats stats;

    void setError(const QString& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (firstError.isEmpty())
            firstError = e;
    }

    // Moves what is queued out under the lock and writes it without holding it.
    void drain() {
        std::vector<Sample> s;
        std::vector<stream::Event> e;
        std::optional<QJsonObject> session;
        {
            std::lock_guard<std::mutex> lock(mutex);
            s.swap(pendingSamples);
            e.swap(pendingEvents);
            session.swap(pendingSession);
        }
        QString error;
        if (!s.empty()) {
            QByteArray bytes;
            bytes.reserve(static_cast<qsizetype>(s.size()) * 56);
            for (const Sample& x : s) {
                appendSampleRow(bytes, x);
                bytes.append('\n');
            }
            if (writeAll(samples, bytes, &error)) {
                std::lock_guard<std::mutex> lock(mutex);
                stats.samples += static_cast<qint64>(s.size());
                ++stats.writes;
            } else {
                setError(error);
            }
        }
        if (!e.empty()) {
            QByteArray bytes;
            for (const auto& x : e) {
                appendEventRow(bytes, x);
                bytes.append('\n');
            }
            if (writeAll(events, bytes, &error)) {
                std::lock_guard<std::mutex> lock(mutex);
                stats.events += static_cast<qint64>(e.size());
            } else {
                setError(error);
            }
        }
        // "samples" counts the rows of samples.csv exactly: those written above and before (a caller's
        // count would miss what was still queued).
        if (session) {
            std::lock_guard<std::mutex> lock(mutex);
            session->insert(QStringLiteral("samples"), static_cast<double>(stats.samples));
        }
        if (session && !saveJson(QDir(dir).filePath(QLatin1String(kSessionJson)), *session, &error))
            setError(error);
    }

    void run() {
        using namespace std::chrono_literals;
        for (;;) {
            bool stop;
            {
                std::unique_lock<std::mutex> lock(mutex);
                wake.wait_for(lock, 250ms, [this] { return stopping; });
                stop = stopping;
            }
            drain();
            if (stop)
                return;
        }
    }
};

SessionWriter::SessionWriter() : d(std::make_unique<Impl>()) {}

SessionWriter::~SessionWriter() {
    close();
}

bool SessionWriter::isOpen() const {
    return d->thread.joinable();
}
QString SessionWriter::dir() const {
    return d->dir;
}

bool SessionWriter::open(const QString& dir, const QJsonObject& session,
                         const std::vector<std::pair<QString, QString>>& metadata, QString* error) {
    auto failWith = [error](const QString& m) {
        if (error)
            *error = m;
        return false;
    };
    if (isOpen())
        return failWith(QStringLiteral("session writer is already open on %1").arg(d->dir));
    QDir qdir(dir);
    if (qdir.exists(QLatin1String(kSamplesCsv)) || qdir.exists(QLatin1String(kSessionJson)))
        return failWith(QStringLiteral("%1 already holds a session; choose a new folder").arg(dir));
    if (!QDir().mkpath(dir))
        return failWith(QStringLiteral("cannot create session folder %1").arg(dir));
    QString e;
    if (!saveJson(qdir.filePath(QLatin1String(kSessionJson)), session, &e))
        return failWith(e);

    d->samples.setFileName(qdir.filePath(QLatin1String(kSamplesCsv)));
    d->events.setFileName(qdir.filePath(QLatin1String(kEventsCsv)));
    const auto mode = QIODevice::WriteOnly | QIODevice::Append | QIODevice::Unbuffered;
    if (!d->samples.open(mode))
        return failWith(QStringLiteral("%1: %2").arg(d->samples.fileName(), d->samples.errorString()));
    if (!d->events.open(mode)) {
        d->samples.close();
        return failWith(QStringLiteral("%1: %2").arg(d->events.fileName(), d->events.errorString()));
    }
    QByteArray head;
    for (const auto& [key, value] : metadata) {
        QByteArray v = value.toUtf8();
        v.replace('\n', ' ');
        head.append("# ").append(key.toUtf8()).append(": ").append(v).append('\n');
    }
    head.append(kSamplesHeader).append('\n');
    if (!writeAll(d->samples, head, &e) || !writeAll(d->events, QByteArray(kEventsHeader).append('\n'), &e)) {
        d->samples.close();
        d->events.close();
        return failWith(e);
    }
    d->dir = qdir.absolutePath();
    d->stopping = false;
    d->firstError.clear();
    d->stats = {};
    d->thread = std::thread([impl = d.get()] { impl->run(); });
    return true;
}

void SessionWriter::append(const QVector<Sample>& samples) {
    std::lock_guard<std::mutex> lock(d->mutex);
    d->pendingSamples.insert(d->pendingSamples.end(), samples.cbegin(), samples.cend());
}

void SessionWriter::append(const stream::Event& event) {
    std::lock_guard<std::mutex> lock(d->mutex);
    d->pendingEvents.push_back(event);
}

void SessionWriter::updateSession(const QJsonObject& session) {
    std::lock_guard<std::mutex> lock(d->mutex);
    d->pendingSession = session;
}

bool SessionWriter::close(QString* error) {
    if (!isOpen()) {
        if (error)
            *error = d->firstError;
        return d->firstError.isEmpty();
    }
    {
        std::lock_guard<std::mutex> lock(d->mutex);
        d->stopping = true;
    }
    d->wake.notify_all();
    d->thread.join(); // its last drain() writes everything queued before close()
    d->samples.close();
    d->events.close();
    if (error)
        *error = d->firstError;
    return d->firstError.isEmpty();
}

QString SessionWriter::error() const {
    std::lock_guard<std::mutex> lock(d->mutex);
    return d->firstError;
}

SessionWriterStats SessionWriter::stats() const {
    std::lock_guard<std::mutex> lock(d->mutex);
    return d->stats;
}

QString newSessionDirName(const QString& parent) {
    const QString base = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QDir p(parent);
    QString name = base;
    for (int n = 2; p.exists(name); ++n)
        name = QStringLiteral("%1-%2").arg(base).arg(n);
    return p.filePath(name);
}

} // namespace northseek::recording
