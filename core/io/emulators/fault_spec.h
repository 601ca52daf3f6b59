#pragma once
// Fault injection for the simulated bench (issue #5). Each --fault SPEC is one of
//   gyro-corrupt-lines=F  gyro-drop-lines=F  gyro-garbage=F  turntable-reject-moves=F      (F a fraction in
//   [0,1]) gyro-hangup-at=T,for=D  turntable-hangup-at=T,for=D   (close the port at T, re-create it D later)
//   turntable-stall-at=T    gyro-rate-hz-at=T,hz=R
// with times in simulated seconds.
#include <QString>
#include <QStringList>

#include <optional>

namespace northseek::emulators {

struct FaultPlan {
    double gyroCorruptFraction = 0.0;
    double gyroDropFraction = 0.0;
    double gyroGarbageFraction = 0.0;
    double turntableRejectFraction = 0.0;
    struct Hangup {
        double at_s = -1.0; // < 0: none
        double for_s = 0.0;
    };
    Hangup gyroHangup, turntableHangup;
    double turntableStallAt_s = -1.0;
    struct RateChange {
        double at_s;
        double hz;
    };
    QList<RateChange> gyroRateChanges;
};

// Parses all specs into one plan; nullopt and *error ("bad fault spec 'x': ...") on the first bad one.
std::optional<FaultPlan> parseFaults(const QStringList& specs, QString* error);

} // namespace northseek::emulators
