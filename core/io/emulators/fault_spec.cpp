#include "core/io/emulators/fault_spec.h"

#include <cmath>

namespace northseek::emulators {

namespace {

bool number(const QString& text, double* out) {
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return false;
    *out = v;
    return true;
}

// "T,key=V": the leading value and one named value.
bool pair(const QString& value, const QString& key, double* first, double* second) {
    const QStringList parts = value.split(QLatin1Char(','));
    if (parts.size() != 2 || !parts[1].trimmed().startsWith(key + QLatin1Char('=')))
        return false;
    return number(parts[0], first) && number(parts[1].trimmed().mid(key.size() + 1), second);
}

} // namespace

std::optional<FaultPlan> parseFaults(const QStringList& specs, QString* error) {
    FaultPlan plan;
    for (const QString& spec : specs) {
        const int eq = spec.indexOf(QLatin1Char('='));
        const QString name = eq < 0 ? spec.trimmed() : spec.left(eq).trimmed();
        const QString value = eq < 0 ? QString() : spec.mid(eq + 1);
        auto fail = [&](const QString& why) {
            if (error)
                *error = QStringLiteral("bad fault spec '%1': %2").arg(spec, why);
            return std::nullopt;
        };
        double a = 0.0, b = 0.0;
        if (name == QLatin1String("gyro-corrupt-lines") || name == QLatin1String("gyro-drop-lines") ||
            name == QLatin1String("gyro-garbage") || name == QLatin1String("turntable-reject-moves")) {
            if (!number(value, &a) || a < 0.0 || a > 1.0)
                return fail(QStringLiteral("expected a fraction in [0, 1], e.g. %1=0.05").arg(name));
            if (name == QLatin1String("gyro-corrupt-lines"))
                plan.gyroCorruptFraction = a;
            else if (name == QLatin1String("gyro-drop-lines"))
                plan.gyroDropFraction = a;
            else if (name == QLatin1String("gyro-garbage"))
                plan.gyroGarbageFraction = a;
            else
                plan.turntableRejectFraction = a;
        } else if (name == QLatin1String("gyro-hangup-at") || name == QLatin1String("turntable-hangup-at")) {
            if (!pair(value, QStringLiteral("for"), &a, &b) || a < 0.0 || b < 0.0)
                return fail(QStringLiteral("expected %1=T,for=D with T, D >= 0 simulated seconds").arg(name));
            auto& h = name.startsWith(QLatin1String("gyro")) ? plan.gyroHangup : plan.turntableHangup;
            h.at_s = a;
            h.for_s = b;
        } else if (name == QLatin1String("turntable-stall-at")) {
            if (!number(value, &a) || a < 0.0)
                return fail(QStringLiteral("expected turntable-stall-at=T with T >= 0 simulated seconds"));
            plan.turntableStallAt_s = a;
        } else if (name == QLatin1String("gyro-rate-hz-at")) {
            if (!pair(value, QStringLiteral("hz"), &a, &b) || a < 0.0 || !(b > 0.0) || b > 10000.0)
                return fail(QStringLiteral("expected gyro-rate-hz-at=T,hz=R with T >= 0 and 0 < R <= 10000"));
            plan.gyroRateChanges.push_back({a, b});
        } else {
            return fail(
                QStringLiteral("unknown fault (known: gyro-corrupt-lines, gyro-drop-lines, gyro-garbage, "
                               "gyro-hangup-at, turntable-hangup-at, turntable-stall-at, "
                               "turntable-reject-moves, gyro-rate-hz-at)"));
        }
    }
    return plan;
}

} // namespace northseek::emulators
