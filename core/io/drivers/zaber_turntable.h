#pragma once
// Zaber ASCII rotary stage (firmware 6/7): units from `get limit.cycle.dist`, BUSY/IDLE polling with `get
// pos`, warning flags and rejections mapped to sentences.
#include "core/io/codecs/zaber.h"
#include "core/io/drivers/turntable_driver.h"

namespace northseek::io {

class ZaberTurntable final : public TurntableDriver {
    Q_OBJECT
public:
    ZaberTurntable(const QString& path, const TurntableSettings& settings, QObject* parent = nullptr);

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

private:
    // Sends `/D [A] command`; onReply gets the decoded reply (OK or RJ); onFail a reason (timeout, corrupt
    // reply).
    void command(const std::string& cmd, bool axis, std::function<void(const codecs::ZaberReply&)> onReply,
                 CommandQueue::OnFail onFail = {}, bool optional = false, double timeout_s = 0.0);
    void startMotionCommand(MotionKind kind, const std::string& cmd, double target, double timeout_s,
                            const QString& what);
    void sendMotionCommand(MotionKind kind, const std::string& cmd, const QString& what, int attempt,
                           std::uint64_t serial);
    void applyFlags(const codecs::ZaberReply& r);
    static constexpr int maxRetries = 5;
    double stepsToDeg(double steps) const { return steps * 360.0 / cycle_; }

    double cycle_ = 0.0; // microsteps per revolution
    DeviceIdentity pending_;
    QString lastFlag_;
    std::uint64_t badReplies_ = 0;
    std::uint64_t alerts_ = 0;
    std::uint64_t motionSerial_ = 0; // which motion a delayed retry belongs to
};

} // namespace northseek::io
