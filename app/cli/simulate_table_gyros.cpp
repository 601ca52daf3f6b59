// simulate --gyro: more single-axis gyros on the simulated table (simulate_table_gyros.h).
#include "app/cli/simulate_table_gyros.h"
#include "app/cli/table_gyro_options.h"
#include "core/io/emulators/simulated_bench.h"

#include <QLocale>

#include <charconv>
#include <cmath>

namespace northseek::cli {

SimulatedTableGyros::SimulatedTableGyros() = default;
SimulatedTableGyros::~SimulatedTableGyros() = default;

bool SimulatedTableGyros::setUp(const QStringList& specs, const SensorSpec& xSensor, double headingDeg,
                                double latitudeDeg, std::uint64_t seed, QString* error) {
    for (int k = 0; k < specs.size(); ++k) {
        GyroSpec g;
        if (!parseGyroSpec(specs[k], &g, error))
            return false;
        for (const Gyro& other : gyros_)
            if (other.name == g.name) {
                *error = QStringLiteral("--gyro %1 is given twice").arg(g.name);
                return false;
            }
        SensorSpec spec = xSensor;
        if (!g.sensor.isEmpty()) {
            QString why;
            const std::optional<SensorSpec> own = emulators::resolveSensor(g.sensor, &why);
            if (!own) {
                *error = QStringLiteral("--gyro %1: %2").arg(g.name, why);
                return false;
            }
            spec = *own;
        }
        // Sampled with the x gyro's rows: its first step and its white noise per sample follow their rate.
        spec.rate_hz = xSensor.rate_hz;
        // Each gyro its own draws: the seed mixed with its index (splitmix64's constant), never the x gyro's.
        const std::uint64_t own = seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(k + 1));
        Gyro gyro;
        gyro.name = g.name;
        gyro.sensor = g.sensor.isEmpty() ? QString::fromStdString(xSensor.name) : g.sensor;
        gyro.azimuth_deg = g.azimuth_deg;
        // A gyro at azimuth gamma on the table points at psi + gamma + theta: the x model's heading turned.
        gyro.model = std::make_unique<noise::GyroModel>(spec, headingDeg + g.azimuth_deg, latitudeDeg, own);
        gyros_.push_back(std::move(gyro));
    }
    return true;
}

void SimulatedTableGyros::addMetadata(std::vector<std::pair<QString, QString>>& meta) const {
    for (const Gyro& g : gyros_) {
        meta.emplace_back(QStringLiteral("gyro_%1_azimuth_deg").arg(g.name),
                          QString::number(g.azimuth_deg, 'g', QLocale::FloatingPointShortest));
        meta.emplace_back(QStringLiteral("gyro_%1_sensor").arg(g.name), g.sensor);
    }
}

QByteArray SimulatedTableGyros::headerSuffix() const {
    QByteArray out;
    for (const Gyro& g : gyros_)
        out.append(",rate_").append(g.name.toUtf8()).append("_dps");
    return out;
}

void SimulatedTableGyros::appendRates(QByteArray& row, const Sample& s) {
    // A moving sample has no angle in the log (NaN): the gyros keep the last one, at rest (those samples are
    // no dwell's); the table's rate only between two consecutive known angles.
    const bool known = std::isfinite(s.table_deg);
    const double table = known ? s.table_deg : lastTable_;
    const double dt = s.t_s - lastT_;
    const double tableRate = known && lastKnown_ && dt > 0.0 ? (table - lastTable_) / dt : 0.0;
    lastKnown_ = known;
    lastT_ = s.t_s;
    lastTable_ = table;
    char buf[40];
    for (Gyro& g : gyros_) {
        const double rate = g.model->rateAt(s.t_s, table, tableRate);
        // Shortest round-trip form: the file holds the model's double exactly, in any locale.
        const auto r = std::to_chars(buf, buf + sizeof buf, rate);
        row.append(',').append(buf, static_cast<qsizetype>(r.ptr - buf));
    }
}

} // namespace northseek::cli
