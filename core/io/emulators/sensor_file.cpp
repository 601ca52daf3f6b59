#include "core/io/emulators/simulated_bench.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>

#include <cmath>

namespace northseek::emulators {

namespace {

// Reads obj[key] into *target when present; false (and *error) when present but not a finite number.
bool readNumber(const QJsonObject& obj, const char* key, double* target, QString* error) {
    const QJsonValue v = obj.value(QLatin1String(key));
    if (v.isUndefined())
        return true;
    if (!v.isDouble() || !std::isfinite(v.toDouble())) {
        if (error)
            *error = QStringLiteral("sensor JSON: '%1' must be a number").arg(QLatin1String(key));
        return false;
    }
    *target = v.toDouble();
    return true;
}

bool onlyKeys(const QJsonObject& obj, const QSet<QString>& allowed, const QString& where, QString* error) {
    for (auto it = obj.begin(); it != obj.end(); ++it)
        if (!allowed.contains(it.key())) {
            if (error)
                *error = QStringLiteral("sensor JSON: unknown key '%1'%2").arg(it.key(), where);
            return false;
        }
    return true;
}

} // namespace

std::optional<SensorSpec> sensorSpecFromJson(const QByteArray& json, QString* error) {
    QJsonParseError pe{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        if (error)
            *error = pe.error != QJsonParseError::NoError
                         ? QStringLiteral("sensor JSON: %1 at offset %2").arg(pe.errorString()).arg(pe.offset)
                         : QStringLiteral("sensor JSON: expected an object");
        return std::nullopt;
    }
    const QJsonObject o = doc.object();
    // Top-level keys of a sensor file, plus those of `northseek-cli allan --json` output (ignored here).
    static const QSet<QString> top{QStringLiteral("name"),
                                   QStringLiteral("preset"),
                                   QStringLiteral("description"),
                                   QStringLiteral("noise"),
                                   QStringLiteral("rate_hz"),
                                   QStringLiteral("lsb_dps"),
                                   QStringLiteral("range_dps"),
                                   QStringLiteral("bias_dps"),
                                   QStringLiteral("scale_factor_ppm"),
                                   QStringLiteral("misalignment_deg"),
                                   QStringLiteral("tilt_deg"),
                                   QStringLiteral("tilt_azimuth_deg"),
                                   QStringLiteral("temperature"),
                                   QStringLiteral("bias_temp_coeff_dps_per_c"),
                                   QStringLiteral("flicker_tau_min_s"),
                                   QStringLiteral("flicker_tau_max_s"),
                                   QStringLiteral("deviation"),
                                   QStringLiteral("tau_s"),
                                   QStringLiteral("dev"),
                                   QStringLiteral("ci_low"),
                                   QStringLiteral("ci_high"),
                                   QStringLiteral("rate_hz_in"),
                                   QStringLiteral("samples"),
                                   QStringLiteral("source")};
    if (!onlyKeys(o, top, QString(), error))
        return std::nullopt;
    SensorSpec s;
    if (o.contains(QLatin1String("preset"))) {
        const auto base = sensorPreset(o.value(QLatin1String("preset")).toString().toStdString());
        if (!base) {
            if (error)
                *error = QStringLiteral("sensor JSON: unknown preset '%1'")
                             .arg(o.value(QLatin1String("preset")).toString());
            return std::nullopt;
        }
        s = *base;
    }
    if (o.contains(QLatin1String("name")))
        s.name = o.value(QLatin1String("name")).toString().toStdString();
    if (s.name.empty())
        s.name = "custom";
    const std::pair<const char*, double*> numbers[] = {
        {"rate_hz", &s.rate_hz},
        {"lsb_dps", &s.lsb_dps},
        {"range_dps", &s.range_dps},
        {"bias_dps", &s.bias_dps},
        {"scale_factor_ppm", &s.scale_factor_ppm},
        {"misalignment_deg", &s.misalignment_deg},
        {"tilt_deg", &s.tilt_deg},
        {"tilt_azimuth_deg", &s.tilt_azimuth_deg},
        {"bias_temp_coeff_dps_per_c", &s.bias_temp_coeff_dps_per_c},
        {"flicker_tau_min_s", &s.flicker_tau_min_s},
        {"flicker_tau_max_s", &s.flicker_tau_max_s}};
    for (const auto& [key, target] : numbers)
        if (!readNumber(o, key, target, error))
            return std::nullopt;
    if (o.contains(QLatin1String("noise"))) {
        const QJsonObject n = o.value(QLatin1String("noise")).toObject();
        static const QSet<QString> keys{
            QStringLiteral("quantization_deg"), QStringLiteral("arw_deg_per_sqrt_h"),
            QStringLiteral("bias_instability_deg_per_h"), QStringLiteral("rrw_deg_per_h_per_sqrt_h"),
            QStringLiteral("rate_ramp_deg_per_h2")};
        if (!onlyKeys(n, keys, QStringLiteral(" in \"noise\""), error))
            return std::nullopt;
        const std::pair<const char*, double*> nn[] = {
            {"quantization_deg", &s.noise.quantization_deg},
            {"arw_deg_per_sqrt_h", &s.noise.arw_deg_per_sqrt_h},
            {"bias_instability_deg_per_h", &s.noise.bias_instability_deg_per_h},
            {"rrw_deg_per_h_per_sqrt_h", &s.noise.rrw_deg_per_h_per_sqrt_h},
            {"rate_ramp_deg_per_h2", &s.noise.rate_ramp_deg_per_h2}};
        for (const auto& [key, target] : nn)
            if (!readNumber(n, key, target, error))
                return std::nullopt;
    }
    if (o.contains(QLatin1String("temperature"))) {
        const QJsonObject t = o.value(QLatin1String("temperature")).toObject();
        static const QSet<QString> keys{QStringLiteral("start_c"), QStringLiteral("final_c"),
                                        QStringLiteral("warmup_tau_s"), QStringLiteral("slow_amplitude_c"),
                                        QStringLiteral("slow_period_s")};
        if (!onlyKeys(t, keys, QStringLiteral(" in \"temperature\""), error))
            return std::nullopt;
        const std::pair<const char*, double*> tt[] = {{"start_c", &s.temperature.start_c},
                                                      {"final_c", &s.temperature.final_c},
                                                      {"warmup_tau_s", &s.temperature.warmup_tau_s},
                                                      {"slow_amplitude_c", &s.temperature.slow_amplitude_c},
                                                      {"slow_period_s", &s.temperature.slow_period_s}};
        for (const auto& [key, target] : tt)
            if (!readNumber(t, key, target, error))
                return std::nullopt;
    }
    const std::string bad = validateSensorSpec(s);
    if (!bad.empty()) {
        if (error)
            *error = QStringLiteral("sensor JSON: %1").arg(QString::fromStdString(bad));
        return std::nullopt;
    }
    return s;
}

std::optional<SensorSpec> sensorSpecFromJsonFile(const QString& path, QString* error) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QStringLiteral("cannot read sensor file %1: %2").arg(path, f.errorString());
        return std::nullopt;
    }
    QString err;
    auto s = sensorSpecFromJson(f.readAll(), &err);
    if (!s && error)
        *error = QStringLiteral("%1: %2").arg(path, err);
    return s;
}

std::optional<SensorSpec> resolveSensor(const QString& presetOrFile, QString* error) {
    if (auto p = sensorPreset(presetOrFile.toStdString()))
        return p;
    if (QFileInfo::exists(presetOrFile))
        return sensorSpecFromJsonFile(presetOrFile, error);
    const QString res = QStringLiteral(":/sensors/%1.json").arg(presetOrFile);
    if (QFileInfo::exists(res))
        return sensorSpecFromJsonFile(res, error);
    if (error) {
        QStringList names;
        for (const auto& n : sensorPresetNames())
            names << QString::fromStdString(n);
        *error = QStringLiteral("unknown sensor '%1' (a preset: %2, or a JSON file)")
                     .arg(presetOrFile, names.join(QStringLiteral(", ")));
    }
    return std::nullopt;
}

} // namespace northseek::emulators
