#pragma once
// The table angle measured: position replies placed on the gyro clock, and the angle of any gyro sample
// interpolated between them (issue #16). Pure C++17.
#include "core/math/clock/local_angle_fit.h"

#include <cstddef>
#include <deque>
#include <limits>
#include <optional>

namespace northseek::clock {

// A reply's reading was taken somewhere between the moment the host sent the query and the moment the reply's
// bytes arrived. Without a device timestamp, Cristian's estimate ("Probabilistic clock synchronization",
// Distributed Computing 3, 1989) is the round trip's midpoint. But a serial device's round trip is lopsided:
// the query reaches it within a USB frame and it reads its position at once, while the reply waits for its
// bytes and then in the USB adapter (FTDI's latency timer holds received bytes up to 16 ms by default) and
// for the host to read it. So the reading is placed at the send time plus half the SMALLEST recent round
// trip: the way there is taken to be as short as it ever is, and whatever a round trip takes beyond that
// minimum is put on the way back. (A midpoint per reply moved each reading by half of that variable part: at
// --accel 200 a millisecond of host jitter is 0.2 s of gyro time, 6 degrees at 30 deg/s.)
//
// A link whose two ways are alike (the simulated bench's pseudo-terminals: one thread wake-up each way, the
// device answering at once) is better served by the midpoint itself: there a loaded host delays the query's
// way (the device's reading) as much as the reply's, and the smallest round trip would put every reading
// early by that delay's mean.
class ReplyTimer {
public:
    enum class Split { SmallestRoundTrip, Midpoint };
    explicit ReplyTimer(std::size_t window = 256, Split split = Split::SmallestRoundTrip);
    // Host time of the reading of a reply to a query sent at sentS that arrived at receivedS (host seconds,
    // one monotonic clock). NaN when either is not finite or the reply came before the query.
    double readingHostS(double sentS, double receivedS);
    double minRoundTripS() const; // over the window (NaN before the first reply)

private:
    std::size_t window_;
    Split split_;
    std::deque<double> rtts_; // the last `window_` round trips, s
};

class AngleTrack {
public:
    // Readings more than this far apart (gyro s) are not interpolated across: the link was down or the
    // polling stopped, and a straight line over the hole could be any number of turns wrong.
    explicit AngleTrack(double maxGapS = 2.0);

    // One reading at gyro time tS. The angle may be wrapped (a rotary stage's 0..360) or unwrapped (GRBL's
    // degrees); it is unwrapped here by continuity: the turn that puts it nearest the previous reading
    // advanced by the last segment's rate. A reading at or before previous ones replaces them (replies come
    // in order, so those were placed too late). false for non-finite input.
    // timeUncS: how far the reading's time may be off, gyro s (NaN: not known), for fittedAt's weights.
    bool add(double tS, double deg, double timeUncS = std::numeric_limits<double>::quiet_NaN());
    void clear();

    // The unwrapped angle at gyro time tS, linear between the readings either side; nullopt outside them, or
    // across a hole longer than maxGapS.
    std::optional<double> angleAt(double tS) const;
    // The unwrapped angle at gyro time tS from every reading within tS +- halfWindowS (fitLocalAngle: a
    // robust local quadratic, so a few readings placed far off do not move it). Where fewer than
    // minEachSide readings lie within halfWindowS on a side (a host stall holds the replies back, then they
    // come in a burst), that side reaches out to its minEachSide-th reading, at most maxHalfWindowS.
    // nullopt while readings do not yet reach that far after tS (ask again later), when a side has too few
    // readings within maxHalfWindowS, or across a hole longer than maxGapS inside the window.
    std::optional<LocalAngleFit> fittedAt(double tS, double halfWindowS, double maxHalfWindowS,
                                          std::size_t minEachSide) const;
    // The angle at tS from the readings of the 3 s up to the one at or before it (the medians of their
    // steps' rates and of their angles carried on at that rate; the rate ending there when fewer than five),
    // for at most aheadS past that reading: past the last reading, or inside a hole too long to interpolate
    // across.
    std::optional<double> extrapolate(double tS, double aheadS) const;
    // Gyro time of the newest reading (NaN when none).
    double lastTimeS() const;
    // The newest rate, deg/s, over the readings of the last baselineS (NaN before two readings, or when the
    // newest two are further apart than maxGapS).
    double lastRateDps() const;
    // Forgets readings older than the one just before tS (the caller will not ask about earlier times).
    void dropBefore(double tS);
    std::size_t size() const { return pts_.size(); }
    std::size_t readings() const { return count_; }

private:
    struct Point {
        double t, deg, unc;
    };
    double rateEndingAt(std::size_t k) const;
    static constexpr double baselineS = 1.0;
    static constexpr double kRobustBaselineS = 3.0; // extrapolate: the readings it takes the rate from
    double maxGapS_;
    std::deque<Point> pts_;
    std::size_t count_ = 0;
    // The last fit and the readings it was made from (first and last time, count): the samples between
    // two readings mostly share one window, and the same readings give the same curve, evaluated anew.
    struct FitCache {
        double first = 0.0, last = 0.0, t0 = 0.0;
        std::size_t n = 0;
        bool valid = false;
        LocalAngleFit fit;
    };
    mutable FitCache fitCache_;
};

} // namespace northseek::clock
