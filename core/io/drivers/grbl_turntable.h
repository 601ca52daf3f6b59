#pragma once
// GRBL 1.1 controller driving a stepper turntable on axis X (degrees): `ok`/`error:N`/`ALARM:N` mapped to
// messages, `?` status polling at <= 5 Hz, G0 moves, jogging for continuous rotation, feed hold + soft reset
// to stop a move without losing position.
#include "core/io/codecs/grbl.h"
#include "core/io/drivers/turntable_driver.h"

#include <limits>

namespace northseek::io {

class GrblTurntable final : public TurntableDriver {
    Q_OBJECT
public:
    GrblTurntable(const QString& path, const TurntableSettings& settings, QObject* parent = nullptr);

    void moveAbsolute(double deg) override;
    void moveRelative(double deg) override;
    void rotateAt(double dps) override;
    void stop() override;
    void home() override;

protected:
    void identify(bool reconnect) override;
    void handleLine(std::string_view line) override;
    void poll() override;
    void sendStop() override;
    double pollHz() const override;

private:
    void line(const std::string& text, std::function<void(const codecs::GrblLine&)> onLine,
              CommandQueue::OnFail onFail, double timeout_s = 0.0, bool optional = false);
    void handleStatus(const codecs::GrblStatus& st);
    void startMove(const std::string& gcode, double target, double distance, const QString& what);
    void sendMove(const std::string& gcode, const QString& what, int attempt, std::uint64_t serial);
    void unlockThen(const QString& why, std::function<void()> next);
    void writeRealtime(char c);
    static constexpr int maxRetries = 5;

    DeviceIdentity pending_;
    QString grblState_;
    bool awaitingFirstStatus_ = false;
    bool statusOutstanding_ = false;
    QElapsedTimer sinceStatusQuery_;
    // Host time the outstanding '?' went out (NaN: not known, as before the first: a report that answers no
    // poll of ours, e.g. during the identification, must not be timed from 0).
    double statusSentHostS_ = std::numeric_limits<double>::quiet_NaN();
    bool resetAfterHold_ = false;
    bool homingEnabled_ = true; // $22, from $$
    int lastError_ = 0;         // the last error:N a command got
    std::uint64_t motionSerial_ = 0;
};

} // namespace northseek::io
