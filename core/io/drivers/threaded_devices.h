#pragma once
// The Turntable / GyroSource objects callers hold: each owns a worker QThread in which its driver (and the
// driver's QSerialPort) lives. Calls are queued into that thread and return at once; the driver's signals
// come back queued and update the cached getters before they are re-emitted.
#include "core/io/gyro_source.h"
#include "core/io/turntable.h"

#include <QThread>
#include <functional>
#include <memory>

namespace northseek::io {

class TurntableDriver;
class GyroDriver;

class ThreadedTurntable final : public Turntable {
public:
    explicit ThreadedTurntable(std::unique_ptr<TurntableDriver> driver, QObject* parent = nullptr);
    ~ThreadedTurntable() override;

    void open() override;
    void close() override;
    void moveAbsolute(double deg) override;
    void moveRelative(double deg) override;
    void rotateAt(double dps) override;
    void stop() override;
    void home() override;

    double position() const override { return status_.position_deg; }
    TurntableStatus status() const override { return status_; }
    DeviceIdentity identity() const override { return identity_; }
    TurntableLimits limits() const override { return limits_; }
    DeviceState state() const override { return state_; }

private:
    void post(std::function<void(TurntableDriver*)> call);

    QThread thread_;
    TurntableDriver* driver_;
    TurntableStatus status_;
    TurntableLimits limits_;
    DeviceIdentity identity_;
    DeviceState state_ = DeviceState::Disconnected;
};

class ThreadedGyroSource final : public GyroSource {
public:
    explicit ThreadedGyroSource(std::unique_ptr<GyroDriver> driver, QObject* parent = nullptr);
    ~ThreadedGyroSource() override;

    void open() override;
    void close() override;
    void start() override;
    void stop() override;

    DeviceIdentity identity() const override { return identity_; }
    double sampleRateHz() const override { return rateHz_; }
    GyroCounters counters() const override { return counters_; }
    DeviceState state() const override { return state_; }

private:
    void post(std::function<void(GyroDriver*)> call);

    QThread thread_;
    GyroDriver* driver_;
    DeviceIdentity identity_;
    GyroCounters counters_;
    double rateHz_ = 0.0;
    DeviceState state_ = DeviceState::Disconnected;
};

} // namespace northseek::io
