#pragma once
// VectorNav ASCII (VN-100/200/300): identity from registers 1/3/4, output type and rate written to registers
// 6/7, $VNYMR or $VNIMU parsed (gyro X in rad/s -> deg/s). The ASCII outputs carry no timestamp: device time
// is the sample count / output rate, cross-checked against the host clock (a mismatch is a warning only: a
// simulated bench may run faster than real time).
#include "core/io/codecs/vectornav.h"
#include "core/io/drivers/gyro_driver.h"

#include <QElapsedTimer>

namespace northseek::io {

class VectorNavGyro final : public GyroDriver {
    Q_OBJECT
public:
    VectorNavGyro(const QString& path, const GyroSettings& settings, QObject* parent = nullptr);

protected:
    void identify(bool reconnect) override;
    void handleLine(std::string_view line) override;
    void streamingChanged(bool on) override;

private:
    void vn(const std::string& body, std::function<void(const codecs::VnSentence&)> onReply,
            CommandQueue::OnFail onFail, bool optional);
    void sample(const codecs::VnSentence& s);
    void checkTimeBase();

    codecs::VnChecksum checksum_;
    int asyncType_;
    DeviceIdentity pending_;
    std::uint64_t sampleIndex_ = 0; // samples since the stream began, lost ones included
    bool inBadRun_ = false;
    QElapsedTimer hostSinceFirst_;
    std::uint64_t indexAtFirst_ = 0;
    bool haveFirst_ = false;
    bool timeBaseWarned_ = false;
};

} // namespace northseek::io
