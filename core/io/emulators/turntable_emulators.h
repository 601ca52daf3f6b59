#pragma once
// Turntable protocol emulators over a TurntableModel: bytes in, bytes out, no I/O (the bench owns the ports
// and the clock). They answer exactly as PROTOCOLS.md describes the devices.
#include "core/math/noise/random.h"
#include "core/math/noise/turntable_model.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <functional>

namespace northseek::emulators {

class TurntableEmulator {
public:
    explicit TurntableEmulator(noise::TurntableModel* table) : table_(table) {}
    virtual ~TurntableEmulator() = default;
    TurntableEmulator(const TurntableEmulator&) = delete;
    TurntableEmulator& operator=(const TurntableEmulator&) = delete;

    // Bytes from the host, handled at the model's current time; returns the device's answer.
    virtual QByteArray receive(const QByteArray& bytes) = 0;
    // Unsolicited output after the model advanced (alerts, a deferred `ok` after homing). Call after
    // advance().
    virtual QByteArray poll() = 0;
    // What the device prints when the port comes up (GRBL's banner; nothing for Zaber).
    virtual QByteArray powerUp() = 0;

    // Fraction of move commands rejected (fault injection turntable-reject-moves).
    void setRejectMoves(double fraction, std::uint64_t seed) {
        rejectFraction_ = fraction;
        rejectRng_ = noise::Random(seed);
    }
    std::function<void(const QString&)> log; // each received line, for -v

protected:
    bool rejectThisMove() { return rejectFraction_ > 0.0 && rejectRng_.uniform() < rejectFraction_; }
    noise::TurntableModel* table_;
    QByteArray pending_; // partial line

private:
    double rejectFraction_ = 0.0;
    noise::Random rejectRng_;
};

struct ZaberConfig {
    int device = 1;
    qint64 cycleMicrosteps = 1536000; // limit.cycle.dist of an X-RSW60A (PROTOCOLS.md, verify)
    double velocityScale = 1.6384;    // velocity data = microsteps/s * this
    qint64 serial = 33857;
    int deviceId = 50419;
    QString version = QStringLiteral("7.38");
    bool replyToBadChecksum = true; // RJ ... BADDATA; false: drop the line silently
};

// Zaber ASCII, firmware 6/7: `/[device] [axis] [msgid] command [args][:CC]`, replies `@DD A [ID] OK|RJ ...`.
class ZaberEmulator final : public TurntableEmulator {
public:
    ZaberEmulator(noise::TurntableModel* table, const ZaberConfig& config = {});
    QByteArray receive(const QByteArray& bytes) override;
    QByteArray poll() override;
    QByteArray powerUp() override { return {}; }

    double degPerMicrostep() const { return 360.0 / static_cast<double>(config_.cycleMicrosteps); }

private:
    QByteArray handleLine(const QByteArray& line);
    QByteArray reply(int axis, const QString& id, bool ok, const QString& data, bool checksum) const;
    QString flag() const;
    QStringList flags() const;
    qint64 positionMicrosteps() const;

    ZaberConfig config_;
    bool alerts_ = false;
    bool checksumsAlways_ = false;
    bool wasBusy_ = false;
    bool alertChecksum_ = false;
    bool noticeInterrupted_ = false;
    bool warnLimit_ = false;
};

struct GrblConfig {
    double stepsPerDeg = 100.0;       // $100
    double maxRateDegPerMin = 1800.0; // $110
    double accelDegPerS2 = 60.0;      // $120
    bool homingEnabled = false;       // $22: with homing on, GRBL boots into Alarm until $H or $X
};

// GRBL 1.1h with the turntable on axis X (degrees): every line answered `ok` / `error:N`, real-time `?` `!`
// `~` 0x18 0x85, jogging, homing.
class GrblEmulator final : public TurntableEmulator {
public:
    GrblEmulator(noise::TurntableModel* table, const GrblConfig& config = {});
    QByteArray receive(const QByteArray& bytes) override;
    QByteArray poll() override;
    QByteArray powerUp() override;

private:
    enum class State { Idle, Run, Jog, Hold, Home, Alarm };
    QByteArray handleLine(const QByteArray& line);
    QByteArray handleSystem(const QByteArray& line);
    QByteArray handleGcode(const QByteArray& line, bool jog);
    QByteArray status() const;
    QString stateName() const;

    GrblConfig config_;
    State state_ = State::Idle;
    bool absolute_ = true; // G90 / G91 modal
    int motionMode_ = 0;   // G0 / G1 modal
    double feedDegPerMin_ = 0.0;
    double holdTarget_ = 0.0, holdVelocity_ = 0.0;
    State heldState_ = State::Idle;
    bool homingOkPending_ = false;
};

} // namespace northseek::emulators
