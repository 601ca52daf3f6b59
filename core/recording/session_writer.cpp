#include "core/recording/session_writer.h"
#include "core/math/parallel_for.h"
#include "core/recording/estimate_json.h"
#include "core/recording/sample_row_format.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <optional>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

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

QString systemReason(int err) {
    return QString::fromLocal8Bit(std::strerror(err));
}

// Writes the whole buffer; one syscall in the usual case. A write that fails part-way (ENOSPC, EIO, EFBIG)
// is cut back to its last complete row, so the file never ends in a torn row: every row written stays
// complete and readable (and nothing more is appended after the first error). *rowsKept (on failure only):
// the complete rows that stayed.
bool writeAll(QFile& f, const char* data, qint64 size, QString* error, qint64* rowsKept = nullptr) {
    const int fd = f.handle();
    const off_t start = ::lseek(fd, 0, SEEK_END);
    qint64 done = 0;
    while (done < size) {
        const ssize_t n = ::write(fd, data + done, static_cast<size_t>(size - done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : ENOSPC; // write(2) returning 0 for a non-empty buffer: no room
            *error = QStringLiteral("%1: %2").arg(f.fileName(), systemReason(err));
            const QByteArrayView written(data, done);
            const qsizetype keep = done > 0 ? written.lastIndexOf('\n') + 1 : 0;
            if (start >= 0 && keep < done && ::ftruncate(fd, start + keep) != 0) {
                // Cannot cut it back: the readers still drop an unterminated last line.
            }
            if (rowsKept)
                *rowsKept = static_cast<qint64>(std::count(data, data + keep, '\n'));
            return false;
        }
        done += n;
    }
    return true;
}

bool writeAll(QFile& f, const QByteArray& bytes, QString* error) {
    return writeAll(f, bytes.constData(), bytes.size(), error);
}

// session.json replaced atomically: written to a temporary file in the same folder, flushed to disk, then
// renamed over the old one. Any error (a full disk, EIO) removes the temporary file and leaves the previous
// session.json as it was: never a partial or empty one.
bool saveJson(const QString& path, const QJsonObject& json, QString* error) {
    const QByteArray bytes = QJsonDocument(json).toJson(QJsonDocument::Indented);
    const QByteArray target = QFile::encodeName(path);
    const QByteArray tmp = target + ".tmp";
    auto failWith = [&](int err, int fd) {
        *error = QStringLiteral("%1: %2").arg(path, systemReason(err));
        if (fd >= 0)
            ::close(fd);
        ::unlink(tmp.constData());
        return false;
    };
    const int fd = ::open(tmp.constData(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        return failWith(errno, -1);
    qint64 done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.constData() + done, static_cast<size_t>(bytes.size() - done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return failWith(n < 0 ? errno : ENOSPC, fd);
        done += n;
    }
    if (::fsync(fd) != 0)
        return failWith(errno, fd);
    if (::close(fd) != 0)
        return failWith(errno, -1);
    if (::rename(tmp.constData(), target.constData()) != 0)
        return failWith(errno, -1);
    return true;
}

// mkdir -p that says why it could not: the first existing ancestor that is not a folder, or the system's
// reason (permission denied, read-only file system, no space) for the component that failed.
bool makeFolder(const QString& dir, QString* error) {
    const QString abs = QFileInfo(dir).absoluteFilePath();
    QStringList missing;
    QString p = abs;
    for (;;) {
        const QFileInfo fi(p);
        if (fi.exists() || fi.isSymLink()) {
            if (!fi.isDir()) {
                *error = QStringLiteral("cannot create session folder %1: %2 is not a folder").arg(dir, p);
                return false;
            }
            break;
        }
        missing.prepend(p);
        const QString parent = fi.absolutePath();
        if (parent == p)
            break;
        p = parent;
    }
    for (const QString& m : missing)
        if (::mkdir(QFile::encodeName(m).constData(), 0755) != 0 && errno != EEXIST) {
            *error = QStringLiteral("cannot create session folder %1: %2").arg(dir, systemReason(errno));
            return false;
        }
    if (::access(QFile::encodeName(abs).constData(), W_OK | X_OK) != 0) {
        *error = QStringLiteral("cannot write in session folder %1: %2").arg(dir, systemReason(errno));
        return false;
    }
    return true;
}

} // namespace

QJsonObject sensorJson(const QString& name, const QString& spec, const NoiseModel& noise) {
    return QJsonObject{{"name", name}, {"spec", spec}, {"noise", noiseModelToJson(noise)}};
}

void appendSampleRow(QByteArray& out, const Sample& s, SampleAxes columns) {
    char row[kMaxSampleRowChars];
    const char* end = formatSampleRow(row, s, columns);
    out.append(row, static_cast<qsizetype>(end - row));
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
    SampleAxes columns = SampleAxes::Single;
    std::thread thread;

    mutable std::mutex mutex;
    std::condition_variable wake;
    bool stopping = false;
    std::vector<Sample> pendingSamples;
    // The storage of the queue drained last, handed back to pendingSamples at the next drain: appends fill
    // pages already mapped instead of faulting in fresh ones for every batch (writer thread only).
    std::vector<Sample> spareSamples;
    std::vector<stream::Event> pendingEvents;
    std::optional<QJsonObject> pendingSession;
    QString firstError;
    SessionWriterStats stats;

    bool failed() const {
        std::lock_guard<std::mutex> lock(mutex);
        return !firstError.isEmpty();
    }

    void setError(const QString& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (firstError.isEmpty())
            firstError = e;
        releaseReserve();
    }

    // Room held back for the last session.json: a file of kReserveBytes made at open and removed at the first
    // failed write (or at close), so that a disk the samples filled still takes the final state ("failed",
    // the message, the exact sample count) instead of leaving "running" for ever.
    static constexpr off_t kReserveBytes = 128 * 1024;
    QByteArray reservePath;
    void makeReserve() {
        const QByteArray path = QFile::encodeName(QDir(dir).filePath(QStringLiteral(".space-reserve")));
        const int fd = ::open(path.constData(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd < 0)
            return;
        // posix_fallocate where the file system has it; otherwise zeros, written for real.
        bool ok = ::posix_fallocate(fd, 0, kReserveBytes) == 0;
        if (!ok) {
            const QByteArray zeros(static_cast<qsizetype>(kReserveBytes), '\0');
            ok = ::pwrite(fd, zeros.constData(), static_cast<size_t>(zeros.size()), 0) == zeros.size();
        }
        ok = ::fsync(fd) == 0 && ok;
        ::close(fd);
        if (ok)
            reservePath = path;
        else
            ::unlink(path.constData()); // no room to hold back: the run goes on without
    }
    void releaseReserve() {
        if (!reservePath.isEmpty())
            ::unlink(reservePath.constData());
        reservePath.clear();
    }

    // The header row once the columns are known (SampleAxes::Auto waits for the first samples). True on a
    // write error (*error set).
    bool writeHeader(SampleAxes chosen, QString* error) {
        columns = chosen;
        return !writeAll(samples, QByteArray(samplesHeader(chosen)).append('\n'), error);
    }

    // A long queue (a simulation, a writer that fell behind) is formatted in chunks of kChunkRows on all
    // cores, each chunk into its own reused buffer, and written in order, one write(2) a chunk; stats count
    // each chunk as it lands, so a producer that waits for the writer (simulate) sees steady progress.
    static constexpr std::size_t kChunkRows = std::size_t(1) << 15;
    // Past this many queued rows, append() wakes the writer instead of letting it sleep out its 250 ms.
    static constexpr std::size_t kPromptRows = std::size_t(1) << 16;
    std::vector<std::unique_ptr<char[]>> chunkBuffers; // kChunkRows * kMaxSampleRowChars each; untouched
                                                       // pages of a buffer are never made resident
    void writeSamples(const std::vector<Sample>& s) {
        const std::size_t chunks = (s.size() + kChunkRows - 1) / kChunkRows;
        const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(hardwareThreads(), chunks));
        while (chunkBuffers.size() < threads)
            chunkBuffers.emplace_back(new char[kChunkRows * kMaxSampleRowChars]); // not zeroed: see above
        std::vector<qint64> lengths(threads);
        for (std::size_t first = 0; first < chunks; first += threads) {
            const std::size_t group = std::min<std::size_t>(threads, chunks - first);
            parallelFor(group, threads, [&](std::size_t i) {
                const std::size_t begin = (first + i) * kChunkRows;
                const std::size_t end = std::min(s.size(), begin + kChunkRows);
                char* const start = chunkBuffers[i].get();
                char* p = start;
                for (std::size_t r = begin; r < end; ++r) {
                    p = formatSampleRow(p, s[r], columns);
                    *p++ = '\n';
                }
                lengths[i] = p - start;
            });
            for (std::size_t i = 0; i < group; ++i) {
                const std::size_t begin = (first + i) * kChunkRows;
                auto rows = static_cast<qint64>(std::min(s.size(), begin + kChunkRows) - begin);
                QString error;
                const bool ok = writeAll(samples, chunkBuffers[i].get(), lengths[i], &error, &rows);
                {
                    std::lock_guard<std::mutex> lock(mutex);
                    stats.samples += rows;
                    ++stats.writes;
                }
                if (!ok) {
                    setError(error);
                    return;
                }
            }
        }
    }

    // Moves what is queued out under the lock and writes it without holding it.
    void drain() {
        std::vector<Sample> s;
        std::vector<stream::Event> e;
        std::optional<QJsonObject> session;
        {
            std::lock_guard<std::mutex> lock(mutex);
            s.swap(pendingSamples);
            pendingSamples.swap(spareSamples);
            e.swap(pendingEvents);
            session.swap(pendingSession);
        }
        QString error;
        {
            // After the first error nothing more is written: the files end where the error struck, with
            // complete rows, and session.json keeps the last state that could be written.
            std::lock_guard<std::mutex> lock(mutex);
            // The final state is still tried once: it may fit where rows did not.
            if (!firstError.isEmpty() && !(session && stopping))
                return;
        }
        if (!s.empty() && !failed() && columns == SampleAxes::Auto) {
            const bool threeAxes =
                std::any_of(s.begin(), s.end(), [](const Sample& x) { return std::isfinite(x.rate_y_dps); });
            if (writeHeader(threeAxes ? SampleAxes::Imu : SampleAxes::Single, &error))
                setError(error);
        }
        if (!s.empty() && !failed())
            writeSamples(s);
        s.clear();
        spareSamples.swap(s);
        if (!e.empty() && !failed()) {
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
                wake.wait_for(lock, 250ms,
                              [this] { return stopping || pendingSamples.size() >= kPromptRows; });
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
                         const std::vector<std::pair<QString, QString>>& metadata, QString* error,
                         SampleAxes columns) {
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
    QString e;
    if (!makeFolder(dir, &e))
        return failWith(e);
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
    if (columns != SampleAxes::Auto)
        head.append(samplesHeader(columns)).append('\n');
    if (!writeAll(d->samples, head, &e) || !writeAll(d->events, QByteArray(kEventsHeader).append('\n'), &e)) {
        d->samples.close();
        d->events.close();
        return failWith(e);
    }
    d->dir = qdir.absolutePath();
    d->columns = columns;
    d->makeReserve();
    d->stopping = false;
    d->firstError.clear();
    d->stats = {};
    d->thread = std::thread([impl = d.get()] { impl->run(); });
    return true;
}

void SessionWriter::append(const QVector<Sample>& samples) {
    bool prompt = false;
    {
        std::lock_guard<std::mutex> lock(d->mutex);
        d->pendingSamples.insert(d->pendingSamples.end(), samples.cbegin(), samples.cend());
        prompt = d->pendingSamples.size() >= Impl::kPromptRows;
    }
    if (prompt)
        d->wake.notify_one();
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
    // Auto with no samples at all: the header still goes in, so the file is a (sample-less) gyro log.
    if (d->columns == SampleAxes::Auto && d->firstError.isEmpty()) {
        QString e;
        if (d->writeHeader(SampleAxes::Single, &e))
            d->setError(e);
    }
    d->samples.close();
    d->events.close();
    d->releaseReserve();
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
