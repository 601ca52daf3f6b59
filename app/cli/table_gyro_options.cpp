// `--gyro NAME=AZIMUTH_DEG[,SENSOR]` of analyze and simulate (table_gyro_options.h).
#include "app/cli/table_gyro_options.h"
#include "core/recording/estimate_json.h"
#include "core/recording/table_gyros.h"

#include <QJsonObject>
#include <QRegularExpression>

#include <cmath>
#include <map>

namespace northseek::cli {

bool readNoiseModel(const QString& spec, NoiseModel* out, QString* error); // cmd_analyze.cpp

bool parseGyroSpec(const QString& text, GyroSpec* out, QString* error) {
    const int eq = text.indexOf(QLatin1Char('='));
    const QString name = text.left(eq).trimmed();
    // The name becomes part of a CSV column (rate_NAME_dps) and a metadata key: one word, no commas.
    static const QRegularExpression word(QStringLiteral("^[A-Za-z0-9]+$"));
    if (eq < 0 || !word.match(name).hasMatch()) {
        *error =
            QStringLiteral("--gyro '%1': expected NAME=AZIMUTH_DEG[,SENSOR] with NAME letters and digits "
                           "(e.g. b=90 or b=90,adis16495)")
                .arg(text);
        return false;
    }
    if (name == QLatin1String("x") || name == QLatin1String("y") || name == QLatin1String("z")) {
        *error =
            QStringLiteral("--gyro %1: x, y and z are the IMU's own axes; name the gyro otherwise").arg(name);
        return false;
    }
    const QString rest = text.mid(eq + 1);
    const int comma = rest.indexOf(QLatin1Char(','));
    bool ok = false;
    const double az = rest.left(comma).trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(az)) {
        *error = QStringLiteral("--gyro %1: the azimuth '%2' is not a number of degrees")
                     .arg(name, rest.left(comma).trimmed());
        return false;
    }
    out->name = name;
    out->azimuth_deg = az;
    out->sensor = comma < 0 ? QString() : rest.mid(comma + 1).trimmed();
    if (comma >= 0 && out->sensor.isEmpty()) {
        *error =
            QStringLiteral("--gyro %1: nothing after the comma (a sensor preset or JSON file)").arg(name);
        return false;
    }
    return true;
}

bool loadTableGyros(const QString& source, const recording::GyroLog& log, const recording::ReadOptions& read,
                    const QStringList& specs, std::vector<analysis::TableGyro>* out, QJsonArray* json,
                    QString* error) {
    auto columns = recording::tableGyroColumns(log);
    if (auto* e = std::get_if<recording::LogError>(&columns)) {
        *error = QString::fromStdString(e->message);
        return false;
    }
    // Header order first, then the --gyro ones the header scan could not see (a .gz log).
    std::vector<GyroSpec> gyros;
    std::map<QString, QString> from; // where each azimuth came from
    for (const auto& c : std::get<std::vector<recording::TableGyroColumn>>(columns)) {
        GyroSpec g;
        g.name = QString::fromStdString(c.name);
        g.azimuth_deg = c.azimuth_deg;
        gyros.push_back(g);
        from[g.name] = QStringLiteral("metadata");
    }
    for (const QString& text : specs) {
        GyroSpec g;
        if (!parseGyroSpec(text, &g, error))
            return false;
        auto it =
            std::find_if(gyros.begin(), gyros.end(), [&](const GyroSpec& s) { return s.name == g.name; });
        if (it != gyros.end() && from[g.name] == QLatin1String("--gyro")) {
            *error = QStringLiteral("--gyro %1 is given twice").arg(g.name);
            return false;
        }
        if (it == gyros.end())
            it = gyros.insert(gyros.end(), g);
        else
            *it = g;
        from[g.name] = QStringLiteral("--gyro");
    }
    for (const GyroSpec& g : gyros) {
        const std::string column = recording::tableGyroColumnName(g.name.toStdString());
        if (!std::isfinite(g.azimuth_deg)) {
            *error =
                QStringLiteral("%1: column %2 is a gyro without an azimuth (give --gyro %3=AZIMUTH_DEG, or a "
                               "'# %4: DEG' line)")
                    .arg(QString::fromStdString(log.path), QString::fromStdString(column), g.name,
                         QString::fromStdString(recording::tableGyroAzimuthKey(g.name.toStdString())));
            return false;
        }
        analysis::TableGyro t;
        t.name = g.name.toStdString();
        t.azimuth_deg = g.azimuth_deg;
        QJsonObject o{{QStringLiteral("name"), g.name},
                      {QStringLiteral("column"), QString::fromStdString(column)},
                      {QStringLiteral("azimuth_deg"), g.azimuth_deg},
                      {QStringLiteral("azimuth_from"), from[g.name]}};
        if (!g.sensor.isEmpty()) {
            NoiseModel m;
            QString why;
            if (!readNoiseModel(g.sensor, &m, &why)) {
                *error = QStringLiteral("--gyro %1: %2").arg(g.name, why);
                return false;
            }
            t.noise = m;
            o.insert(QStringLiteral("sensor"), g.sensor);
            o.insert(QStringLiteral("noise"), recording::noiseModelToJson(m));
        } else {
            o.insert(QStringLiteral("sensor"), QJsonValue::Null);
            o.insert(QStringLiteral("noise"), QJsonValue::Null);
        }
        if (source == QLatin1String("-")) {
            *error =
                QStringLiteral("--gyro %1: stdin can be read only once; give the log as a file").arg(g.name);
            return false;
        }
        auto rates = recording::tableGyroRates(source.toStdString(), column, read, log.samples.size());
        if (auto* e = std::get_if<recording::LogError>(&rates)) {
            *error = QString::fromStdString(e->message);
            return false;
        }
        t.rates_dps = std::move(std::get<std::vector<double>>(rates));
        out->push_back(std::move(t));
        json->append(o);
    }
    return true;
}

} // namespace northseek::cli
