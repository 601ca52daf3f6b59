#pragma once
// simulate --gyro NAME=AZIMUTH_DEG[,SENSOR] (issue 17): more single-axis gyros on the simulated table, each
// its own GyroModel (its sensor's whole error model, default the --sensor one, its own random draws) with
// its sensitive axis AZIMUTH_DEG clockwise from the x gyro's, written as rate_NAME_dps columns after the
// log's own, with `# gyro_NAME_azimuth_deg` / `# gyro_NAME_sensor` lines (FILES.md "Gyro log CSV").
#include "core/math/noise/gyro_model.h"
#include "core/math/noise/sensor_spec.h"
#include "core/stream/sample.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace northseek::cli {

class SimulatedTableGyros {
public:
    // Out of line: the models are built and destroyed in one translation unit.
    SimulatedTableGyros();
    ~SimulatedTableGyros();
    SimulatedTableGyros(const SimulatedTableGyros&) = delete;
    SimulatedTableGyros& operator=(const SimulatedTableGyros&) = delete;

    // From the --gyro values; false with a one-line reason (a bad spec, an unknown sensor, a repeated name).
    bool setUp(const QStringList& specs, const SensorSpec& xSensor, double headingDeg, double latitudeDeg,
               std::uint64_t seed, QString* error);
    bool empty() const { return gyros_.empty(); }

    // The metadata lines (key, value) every gyro adds.
    void addMetadata(std::vector<std::pair<QString, QString>>& meta) const;
    // ",rate_b_dps,rate_c_dps" for the header row.
    QByteArray headerSuffix() const;
    // Appends ",<rate>,<rate>" for sample s: each model advanced to s.t_s at s's table angle (the rate
    // from the angle's change since the previous sample). Call once per row, in order.
    void appendRates(QByteArray& row, const Sample& s);

private:
    struct Gyro {
        QString name, sensor;
        double azimuth_deg = 0.0;
        std::unique_ptr<noise::GyroModel> model;
    };
    std::vector<Gyro> gyros_;
    double lastT_ = 0.0, lastTable_ = 0.0;
    bool lastKnown_ = false;
};

} // namespace northseek::cli
