#include "core/math/angles.h"
#include "core/math/units.h"

#include <cmath>

namespace northseek::angles {

double wrap360(double deg) {
    if (!std::isfinite(deg))
        return deg;
    double r = std::fmod(deg, 360.0);
    if (r < 0.0)
        r += 360.0;
    // fmod of a tiny negative number plus 360 rounds to exactly 360; fold it back into the interval.
    if (r >= 360.0)
        r -= 360.0;
    return r;
}

double wrap180(double deg) {
    if (!std::isfinite(deg))
        return deg;
    double r = wrap360(deg + 180.0) - 180.0;
    return r;
}

double signedDifference(double to, double from) { return wrap180(to - from); }

double absoluteDifference(double a, double b) { return std::fabs(signedDifference(a, b)); }

} // namespace northseek::angles

namespace northseek::units {

double horizontalEarthRateDegPerS(double latitudeDeg) { return earthRateDegPerS * std::cos(degToRad(latitudeDeg)); }

} // namespace northseek::units
