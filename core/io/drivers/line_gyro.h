#pragma once
// Gyro bridges that stream text lines without being asked: `$GYR` (device microseconds, unwrapped), plain CSV
// (`t_s,rate_dps[,temp_c]`) and Murata `G:... GS:...` raw counts (scaled by murataLsbPerDps; time from the
// sample count and rateHz, as the line carries none). Sequence gaps are found from device time.
#include "core/io/codecs/gyr.h"
#include "core/io/drivers/gyro_driver.h"

namespace northseek::io {

class LineGyro final : public GyroDriver {
    Q_OBJECT
public:
    enum class Format { Gyr, Csv, Murata };
    LineGyro(const QString& path, const GyroSettings& settings, Format format, QObject* parent = nullptr);

protected:
    void identify(bool reconnect) override;
    void handleLine(std::string_view line) override;

private:
    void accept(double t_s, GyroReading r, int axes);

    Format format_;
    codecs::MicrosUnwrapper unwrap_;
    double offset_s_ = 0.0; // added to device time after the device clock restarted
    double lastT_ = std::numeric_limits<double>::quiet_NaN();
    double dtEstimate_ = 0.0; // running estimate of the sample interval
    int dtSamples_ = 0;
    std::uint64_t murataCount_ = 0;
    bool identifiedOnce_ = false;
    bool waitingForFirst_ = true;
};

} // namespace northseek::io
