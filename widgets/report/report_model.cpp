#include "widgets/report/report_model.h"

#include "core/math/units.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace northseek::report {

QString formatHeading(double deg) {
    return std::isfinite(deg) ? QString::number(deg, 'f', 2) : QStringLiteral("–");
}

QString formatSigma(double deg) {
    return std::isfinite(deg) ? QString::number(deg, 'f', 2) : QStringLiteral("–");
}

QString formatNumber(double v, int significant) {
    if (!std::isfinite(v))
        return QStringLiteral("–");
    return QString::number(v, 'g', significant);
}

namespace {

// session.json is written by the experiment engine; these are the names it uses (first) and the obvious
// alternatives, so that a hand-written or older session still reads.
QJsonValue pick(const QJsonObject& o, std::initializer_list<const char*> keys) {
    for (const char* k : keys) {
        const auto it = o.constFind(QLatin1String(k));
        if (it != o.constEnd() && !it->isNull() && !it->isUndefined())
            return *it;
    }
    return {};
}

QString pickString(const QJsonObject& o, std::initializer_list<const char*> keys) {
    const QJsonValue v = pick(o, keys);
    if (v.isString())
        return v.toString();
    if (v.isDouble())
        return QString::number(v.toDouble());
    return {};
}

double pickNumber(const QJsonObject& o, std::initializer_list<const char*> keys) {
    const QJsonValue v = pick(o, keys);
    if (v.isDouble())
        return v.toDouble();
    if (v.isString()) {
        bool ok = false;
        const double d = v.toString().toDouble(&ok);
        if (ok)
            return d;
    }
    return nan;
}

HeadingEstimate estimateFromJson(const QJsonObject& o) {
    HeadingEstimate e;
    e.method = pickString(o, {"method", "name"}).toStdString();
    e.heading_deg = pickNumber(o, {"heading_deg"});
    e.sigma_deg = pickNumber(o, {"sigma_deg"});
    e.valid = o.contains(QLatin1String("valid")) ? o.value(QLatin1String("valid")).toBool()
                                                 : std::isfinite(e.heading_deg) && std::isfinite(e.sigma_deg);
    e.error = pickString(o, {"error", "message"}).toStdString();
    const QJsonArray ci = o.value(QLatin1String("ci95_deg")).toArray();
    e.ci95_low_deg = ci.size() == 2 ? ci[0].toDouble(nan) : nan;
    e.ci95_high_deg = ci.size() == 2 ? ci[1].toDouble(nan) : nan;
    e.amplitude_dps = pickNumber(o, {"amplitude_dps"});
    e.amplitude_sigma_dps = pickNumber(o, {"amplitude_sigma_dps"});
    e.latitude_from_amplitude_deg = pickNumber(o, {"latitude_from_amplitude_deg"});
    e.bias_dps = pickNumber(o, {"bias_dps"});
    e.total_time_s = pickNumber(o, {"total_time_s"});
    for (const QJsonValue& pv : o.value(QLatin1String("positions")).toArray()) {
        const QJsonObject p = pv.toObject();
        PositionMean m;
        m.table_deg = pickNumber(p, {"table_deg"});
        m.mean_rate_dps = pickNumber(p, {"mean_rate_dps"});
        m.sem_dps = pickNumber(p, {"sem_dps"});
        m.samples = long(pickNumber(p, {"samples"}));
        m.t_mid_s = pickNumber(p, {"t_mid_s"});
        m.residual_dps = pickNumber(p, {"residual_dps"});
        e.positions.push_back(m);
    }
    for (const QJsonValue& d : o.value(QLatin1String("diagnostics")).toArray())
        e.diagnostics.push_back(d.toString().toStdString());
    return e;
}

// results may be {"methods": [...]}, a bare array, an object keyed by method, or one analyze object.
std::vector<QJsonObject> resultObjects(const QJsonValue& results) {
    std::vector<QJsonObject> out;
    if (results.isArray()) {
        for (const QJsonValue& v : results.toArray())
            if (v.isObject())
                out.push_back(v.toObject());
        return out;
    }
    if (!results.isObject())
        return out;
    const QJsonObject o = results.toObject();
    if (o.value(QLatin1String("methods")).isArray())
        return resultObjects(o.value(QLatin1String("methods")));
    if (o.contains(QLatin1String("heading_deg"))) {
        out.push_back(o);
        return out;
    }
    for (auto it = o.constBegin(); it != o.constEnd(); ++it) {
        if (!it->isObject())
            continue;
        QJsonObject m = it->toObject();
        if (!m.contains(QLatin1String("method")))
            m.insert(QLatin1String("method"), it.key());
        if (m.contains(QLatin1String("heading_deg")) || m.contains(QLatin1String("error")))
            out.push_back(m);
    }
    return out;
}

// A minimal RFC 4180 line splitter: events.csv messages may hold commas inside quotes.
QStringList splitCsvLine(const QString& line) {
    QStringList out;
    QString cur;
    bool quoted = false;
    for (int i = 0; i < line.size(); ++i) {
        const QChar ch = line[i];
        if (quoted) {
            if (ch == QLatin1Char('"')) {
                if (i + 1 < line.size() && line[i + 1] == QLatin1Char('"')) {
                    cur += ch;
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                cur += ch;
            }
        } else if (ch == QLatin1Char('"')) {
            quoted = true;
        } else if (ch == QLatin1Char(',')) {
            out << cur;
            cur.clear();
        } else {
            cur += ch;
        }
    }
    out << cur;
    return out;
}

void readEvents(const QString& path, ReportModel* m) {
    QFile f(path);
    if (!f.exists()) {
        m->notesForReader << QStringLiteral("The session has no events.csv.");
        return;
    }
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        m->notesForReader << QStringLiteral("events.csv could not be read: %1.").arg(f.errorString());
        return;
    }
    QStringList header;
    int colT = -1, colWall = -1, colKind = -1, colMsg = -1, colState = -1;
    static const QRegularExpression faultRe(
        QStringLiteral("fault|error|fail|hang|disconnect|lost|timeout|timed out|stall|corrupt|abort"),
        QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression recoveryRe(QStringLiteral("recover|reconnect|resum|repeat|retry|restor"),
                                               QRegularExpression::CaseInsensitiveOption);
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        const QStringList cols = splitCsvLine(line);
        if (header.isEmpty()) {
            header = cols;
            for (int i = 0; i < header.size(); ++i) {
                const QString h = header[i].trimmed().toLower();
                if (colT < 0 && (h == QLatin1String("t_s") || h == QLatin1String("device_t_s") ||
                                 h == QLatin1String("time_s")))
                    colT = i;
                else if (colWall < 0 && (h.startsWith(QLatin1String("wall")) || h == QLatin1String("utc") ||
                                         h == QLatin1String("timestamp") || h == QLatin1String("time")))
                    colWall = i;
                else if (colKind < 0 && (h == QLatin1String("kind") || h == QLatin1String("type") ||
                                         h == QLatin1String("event")))
                    colKind = i;
                else if (colState < 0 && h == QLatin1String("state"))
                    colState = i;
                else if (colMsg < 0 && (h == QLatin1String("message") || h == QLatin1String("detail") ||
                                        h == QLatin1String("details") || h == QLatin1String("text")))
                    colMsg = i;
            }
            continue;
        }
        auto col = [&](int i) { return i >= 0 && i < cols.size() ? cols[i].trimmed() : QString(); };
        EventRow e;
        bool ok = false;
        const double t = col(colT).toDouble(&ok);
        e.t_s = ok ? t : nan;
        e.wall = col(colWall);
        e.kind = col(colKind);
        e.message = col(colMsg);
        if (colState >= 0 && !col(colState).isEmpty())
            e.message =
                e.message.isEmpty() ? col(colState) : col(colState) + QStringLiteral(": ") + e.message;
        if (colMsg < 0 && colKind < 0)
            e.message = line;
        const QString all = e.kind + QLatin1Char(' ') + e.message;
        e.recovery = all.contains(recoveryRe);
        e.fault = !e.recovery && all.contains(faultRe);
        m->events.push_back(e);
    }
}

void readSession(const QJsonObject& s, ReportModel* m) {
    m->sessionId = pickString(s, {"session_id", "id", "name"});
    if (m->sessionId.isEmpty())
        m->sessionId = QFileInfo(m->dir).fileName();
    m->startTime = pickString(s, {"start_time", "start", "started", "started_at", "start_utc"});
    m->endTime = pickString(s, {"end_time", "end", "ended", "ended_at", "end_utc"});
    m->notes = pickString(s, {"notes", "operator_notes", "note"});
    m->softwareVersion = pickString(s, {"software_version", "software", "version"});
    m->latitude_deg = pickNumber(s, {"latitude_deg", "latitude"});

    const QJsonValue sensor = pick(s, {"sensor", "sensor_preset"});
    if (sensor.isString())
        m->sensor = sensor.toString();
    else if (sensor.isObject())
        m->sensor = pickString(sensor.toObject(), {"name", "preset", "model"});

    const QJsonValue plan = pick(s, {"plan"});
    if (plan.isObject()) {
        const QJsonObject p = plan.toObject();
        m->planName = pickString(p, {"name"});
        m->planScheme = pickString(p, {"scheme"});
        QStringList parts;
        const QJsonArray pos = p.value(QLatin1String("positions_deg")).toArray();
        if (!pos.isEmpty()) {
            QStringList angles;
            for (const QJsonValue& a : pos)
                angles << QString::number(a.toDouble());
            parts << (pos.size() <= 12
                          ? QStringLiteral("positions %1 deg").arg(angles.join(QStringLiteral(", ")))
                          : QStringLiteral("%1 positions").arg(pos.size()));
        }
        auto num = [&](const char* key, const QString& fmt) {
            const double v = pickNumber(p, {key});
            if (std::isfinite(v) && v != 0.0)
                parts << fmt.arg(v);
        };
        num("dwell_s", QStringLiteral("dwell %1 s"));
        num("settle_s", QStringLiteral("settle %1 s"));
        num("sweeps", QStringLiteral("%1 sweep(s)"));
        const QString order = pickString(p, {"order"});
        if (!order.isEmpty())
            parts << QStringLiteral("order %1").arg(order);
        num("rate_dps", QStringLiteral("rotation %1 deg/s"));
        num("revolutions", QStringLiteral("%1 revolutions"));
        num("duration_s", QStringLiteral("duration %1 s"));
        num("warmup_s", QStringLiteral("warm-up %1 s"));
        m->planSummary = parts.join(QStringLiteral(", "));
    } else if (plan.isString()) {
        m->planName = plan.toString();
    }
    if (m->sensor.isEmpty() && plan.isObject())
        m->sensor = pickString(plan.toObject(), {"sensor"});

    const QJsonValue devices = pick(s, {"devices"});
    auto addDevice = [&](const QString& role, const QJsonValue& v) {
        DeviceRow d;
        d.role = role;
        if (v.isObject()) {
            const QJsonObject o = v.toObject();
            if (d.role.isEmpty())
                d.role = pickString(o, {"role", "kind", "type"});
            d.model = pickString(o, {"model", "name", "device"});
            d.identity = pickString(o, {"identity", "serial", "id", "firmware"});
            d.port = pickString(o, {"port", "path"});
            d.protocol = pickString(o, {"protocol"});
        } else {
            d.identity = v.toVariant().toString();
        }
        m->devices.push_back(d);
    };
    if (devices.isArray()) {
        for (const QJsonValue& v : devices.toArray())
            addDevice({}, v);
    } else if (devices.isObject()) {
        const QJsonObject o = devices.toObject();
        for (auto it = o.constBegin(); it != o.constEnd(); ++it)
            addDevice(it.key(), *it);
    }

    for (const QJsonObject& r : resultObjects(pick(s, {"results", "result"}))) {
        MethodResult mr;
        mr.json = r;
        mr.estimate = estimateFromJson(r);
        mr.recorded = true;
        m->methods.push_back(mr);
    }
    const QString preferred = pickString(s, {"primary_method", "method"});
    for (size_t i = 0; i < m->methods.size(); ++i)
        if (m->methods[i].estimate.valid &&
            QString::fromStdString(m->methods[i].estimate.method) == preferred)
            m->primary = int(i);
    // The fit is the estimator METHOD.md recommends; the others are shown for comparison.
    static const char* order[] = {"fit", "continuous", "kalman", "four-position", "two-position"};
    for (const char* name : order) {
        if (m->primary >= 0)
            break;
        for (size_t i = 0; i < m->methods.size(); ++i)
            if (m->methods[i].estimate.valid && m->methods[i].estimate.method == name) {
                m->primary = int(i);
                break;
            }
    }
    for (size_t i = 0; i < m->methods.size() && m->primary < 0; ++i)
        if (m->methods[i].estimate.valid)
            m->primary = int(i);
}

} // namespace

bool loadReportModel(const QString& sessionDir, ReportModel* m, QString* error, const Progress& progress) {
    auto report = [&](double f, const QString& what) {
        if (progress)
            progress(f, what);
    };
    auto failWith = [&](const QString& msg) {
        if (error)
            *error = msg;
        return false;
    };
    *m = ReportModel{};
    const QFileInfo dirInfo(sessionDir);
    if (!dirInfo.exists())
        return failWith(QStringLiteral("%1 does not exist").arg(sessionDir));
    if (!dirInfo.isDir())
        return failWith(QStringLiteral("%1 is not a session folder (expected a folder with session.json)")
                            .arg(sessionDir));
    m->dir = dirInfo.absoluteFilePath();
    const QDir dir(m->dir);
    report(0.0, QStringLiteral("reading session.json"));
    QFile sf(dir.filePath(QStringLiteral("session.json")));
    if (!sf.exists())
        return failWith(QStringLiteral("no session.json in %1 (not a session folder?)").arg(sessionDir));
    if (!sf.open(QIODevice::ReadOnly))
        return failWith(QStringLiteral("cannot read %1: %2").arg(sf.fileName(), sf.errorString()));
    QJsonParseError pe{};
    const QJsonDocument doc = QJsonDocument::fromJson(sf.readAll(), &pe);
    if (pe.error != QJsonParseError::NoError)
        return failWith(QStringLiteral("%1: invalid JSON at offset %2: %3")
                            .arg(sf.fileName())
                            .arg(pe.offset)
                            .arg(pe.errorString()));
    if (!doc.isObject())
        return failWith(QStringLiteral("%1: expected a JSON object").arg(sf.fileName()));
    m->session = doc.object();
    readSession(m->session, m);

    report(0.1, QStringLiteral("reading events.csv"));
    readEvents(dir.filePath(QStringLiteral("events.csv")), m);

    const QString scheme = m->planScheme.toLower();
    m->isStatic = scheme == QLatin1String("static") || (m->methods.empty() && !m->hasTable);
    if (m->title.isEmpty())
        m->title = m->isStatic ? QStringLiteral("Gyro noise characterization")
                               : QStringLiteral("North-finding report");
    report(1.0, QStringLiteral("session read"));
    return true;
}

} // namespace northseek::report
