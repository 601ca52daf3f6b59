#include "core/io/drivers/line_gyro.h"

#include "core/io/transport/serial_link.h"

#include <cmath>

namespace northseek::io {

LineGyro::LineGyro(const QString& path, const GyroSettings& settings, Format format, QObject* parent)
    : GyroDriver(path, settings,
                 format == Format::Gyr   ? QStringLiteral("gyr")
                 : format == Format::Csv ? QStringLiteral("csv")
                                         : QStringLiteral("murata"),
                 parent),
      format_(format) {
    if (settings_.rateHz > 0)
        setRate(settings_.rateHz);
    else if (format_ == Format::Murata)
        setRate(1000.0);
}

void LineGyro::identify(bool reconnect) {
    Q_UNUSED(reconnect);
    // A bridge has nothing to ask: it is identified by its first valid line. The device always streams, so
    // the watchdog runs whenever the port is open.
    waitingForFirst_ = true;
    link_->setWatchdog(settings_.watchdog_s);
}

void LineGyro::handleLine(std::string_view line) {
    switch (format_) {
    case Format::Gyr: {
        bool any = false;
        const std::size_t junk = codecs::forEachSentence(line, [&](std::string_view s) {
            any = true;
            const auto d = codecs::decodeGyr(s);
            count(d, s);
            if (!d.ok())
                return;
            GyroReading r;
            r.rate_dps = d.value->rate_dps[0];
            r.ry_dps = d.value->rate_dps[1];
            r.rz_dps = d.value->rate_dps[2];
            r.temp_c = d.value->temp_c;
            r.status = d.value->status;
            accept(unwrap_.seconds(d.value->t_us), r, d.value->axes);
        });
        if (!any) {
            const auto d = codecs::decodeGyr(line); // '#' comments are Ignored; anything else is junk
            if (d.error == codecs::DecodeError::Ignored)
                frames_.count(d);
            else
                dropped(junk);
        } else {
            dropped(junk);
        }
        break;
    }
    case Format::Csv: {
        const auto d = codecs::decodeCsvGyro(line);
        count(d, line);
        if (!d.ok())
            return;
        GyroReading r;
        r.rate_dps = d.value->rate_dps;
        r.temp_c = d.value->temp_c;
        accept(d.value->t_s, r, 1);
        break;
    }
    case Format::Murata: {
        const auto d = codecs::decodeMurata(line);
        count(d, line);
        if (!d.ok())
            return;
        GyroReading r;
        r.rate_dps = double(d.value->rate_lsb) / settings_.murataLsbPerDps;
        r.status = d.value->gyroStatus;
        accept(double(murataCount_++) / rateHz_, r, 1);
        break;
    }
    }
}

void LineGyro::accept(double raw_t, GyroReading r, int axes) {
    double t = raw_t + offset_s_;
    if (std::isfinite(lastT_)) {
        const double dt = t - lastT_;
        if (dt <= 0.0 && format_ != Format::Murata) {
            // The device clock went back (bridge restarted): continue the time base one interval later.
            const double step = dtEstimate_ > 0 ? dtEstimate_ : (rateHz_ > 0 ? 1.0 / rateHz_ : 1e-3);
            offset_s_ += lastT_ + step - t;
            emit warning(
                QStringLiteral("gyro clock jumped back by %1 s (device restarted?); time continues from "
                               "the last sample")
                    .arg(-dt, 0, 'f', 6));
            t = lastT_ + step;
        } else {
            const double nominal = settings_.rateHz > 0 ? 1.0 / settings_.rateHz : dtEstimate_;
            if (nominal > 0 && dt > 1.5 * nominal) {
                const auto missed = static_cast<std::uint64_t>(std::llround(dt / nominal)) - 1;
                noteGap(lastT_, missed);
            } else if (dt > 0) {
                // Running mean of the interval over the first samples, then a slow EMA (rate changes).
                ++dtSamples_;
                dtEstimate_ = dtSamples_ <= 32 ? dtEstimate_ + (dt - dtEstimate_) / dtSamples_
                                               : dtEstimate_ + (dt - dtEstimate_) / 256.0;
                if (settings_.rateHz <= 0 &&
                    (dtSamples_ == 32 || (dtSamples_ > 32 && dtSamples_ % 1024 == 0)))
                    setRate(1.0 / dtEstimate_);
            }
        }
    }
    lastT_ = t;
    r.t_s = t;
    if (waitingForFirst_) {
        waitingForFirst_ = false;
        DeviceIdentity id;
        id.protocol = protocol_;
        id.port = path_;
        id.model = format_ == Format::Gyr   ? QStringLiteral("$GYR bridge (%1 axis)").arg(axes)
                   : format_ == Format::Csv ? QStringLiteral("CSV gyro stream")
                                            : QStringLiteral("Murata raw stream");
        connectedAs(id);
    }
    deliver(r);
}

} // namespace northseek::io
