#include "core/recording/session_reader.h"
#include "core/recording/estimate_json.h"
#include "core/recording/session_writer.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>
#include <limits>

namespace northseek::recording {

namespace {

// Splits one CSV line (RFC 4180 quoting, as appendEventRow writes it).
QStringList splitCsv(const QString& line) {
    QStringList fields;
    QString cur;
    bool quoted = false;
    for (int i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == QLatin1Char('"')) {
                if (i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                    cur += c;
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                cur += c;
            }
        } else if (c == QLatin1Char('"')) {
            quoted = true;
        } else if (c == QLatin1Char(',')) {
            fields << cur;
            cur.clear();
        } else {
            cur += c;
        }
    }
    fields << cur;
    return fields;
}

} // namespace

bool isSessionDir(const QString& path) {
    const QDir d(path);
    return QFileInfo(path).isDir() && d.exists(QLatin1String(kSessionJson)) &&
           d.exists(QLatin1String(kSamplesCsv));
}

bool readSessionInfo(const QString& dir, SessionInfo* out, QString* error) {
    const QString path = QDir(dir).filePath(QLatin1String(kSessionJson));
    // A regular file of sane size (a FIFO would block the open, /dev/zero never end).
    const QFileInfo fi(path);
    if (fi.exists() && !fi.isDir() &&
        !(fi.isFile() && fi.size() >= 0 && QFileInfo(fi.canonicalFilePath()).isFile())) {
        *error = QStringLiteral("%1: not a regular file").arg(path);
        return false;
    }
    if (fi.size() > 64 * 1024 * 1024) {
        *error = QStringLiteral("%1: not a session file (larger than 64 MB)").arg(path);
        return false;
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: %2").arg(path, f.errorString());
        return false;
    }
    QJsonParseError pe;
    // A regular file at most 64 MB (checked above): readAll takes its size, where read(64 MB) would allocate
    // the whole cap on every read.
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        *error = QStringLiteral("%1: not a session file (%2)")
                     .arg(path, pe.error != QJsonParseError::NoError ? pe.errorString()
                                                                     : QStringLiteral("no object"));
        return false;
    }
    out->json = doc.object();
    out->state = out->json.value(QLatin1String("state")).toString();
    out->latitudeDeg = out->json.value(QLatin1String("latitude_deg")).toDouble(std::nan(""));
    out->complete = !out->state.isEmpty() && out->state != QLatin1String("running");
    return true;
}

std::optional<RecordedSensor> recordedSensor(const QJsonObject& session) {
    const QJsonObject s = session.value(QLatin1String("sensor")).toObject();
    RecordedSensor r;
    r.name = s.value(QLatin1String("name")).toString();
    QString ignored;
    if (!noiseModelFromJson(s.value(QLatin1String("noise")).toObject(), &r.noise, &ignored))
        return std::nullopt;
    return r;
}

bool readSessionEvents(const QString& dir, QVector<stream::Event>* out, QString* error,
                       QStringList* skipped) {
    const QString path = QDir(dir).filePath(QLatin1String(kEventsCsv));
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: %2").arg(path, f.errorString());
        return false;
    }
    const QByteArray all = f.readAll();
    // A crash may leave a last line without its newline: it is incomplete, so it is not an event.
    const qsizetype end = all.lastIndexOf('\n') + 1;
    const QList<QByteArray> lines = all.left(end).split('\n');
    out->clear();
    if (skipped)
        skipped->clear();
    auto skip = [&](int line, const QString& problem) {
        if (skipped)
            *skipped << QStringLiteral("%1:%2: %3").arg(path).arg(line).arg(problem);
    };
    int lineNo = 0;
    for (const QByteArray& raw : lines) {
        ++lineNo;
        if (raw.isEmpty() || raw.startsWith('#'))
            continue;
        if (lineNo == 1 || raw == kEventsHeader)
            continue;
        const QStringList fields = splitCsv(QString::fromUtf8(raw));
        if (fields.size() != 5) {
            skip(lineNo, QStringLiteral("expected 5 fields (%1), found %2")
                             .arg(QLatin1String(kEventsHeader))
                             .arg(fields.size()));
            continue;
        }
        stream::Event e;
        bool ok = true;
        e.t_s = fields[0].isEmpty() ? std::numeric_limits<double>::quiet_NaN() : fields[0].toDouble(&ok);
        const QDateTime host = QDateTime::fromString(fields[1], Qt::ISODateWithMs);
        if (!ok || !host.isValid()) {
            skip(lineNo, QStringLiteral("bad time field"));
            continue;
        }
        e.host_ms = host.toMSecsSinceEpoch();
        const std::optional<stream::EventKind> kind = stream::parseEventKind(fields[2]);
        if (!kind) {
            skip(lineNo, QStringLiteral("unknown kind '%1'").arg(fields[2]));
            continue;
        }
        e.kind = *kind;
        e.position = fields[3].isEmpty() ? -1 : fields[3].toInt(&ok);
        if (!ok) {
            skip(lineNo, QStringLiteral("bad position field"));
            continue;
        }
        e.message = fields[4];
        out->append(e);
    }
    return true;
}

} // namespace northseek::recording
