#pragma once
// Units and physical constants. Angles are degrees at every interface and radians inside the math
// (METHOD.md section 1). Everything here is constexpr so it costs nothing and can be checked at compile time.

namespace northseek::units {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double degPerRad = 180.0 / pi;
inline constexpr double radPerDeg = pi / 180.0;
inline constexpr double secondsPerHour = 3600.0;

// WGS84 Earth rotation rate (sidereal), NIMA TR8350.2. Not 360 deg / 24 h, which is 0.27 % low.
inline constexpr double earthRateRadPerS = 7.292115e-5;
inline constexpr double earthRateDegPerS = earthRateRadPerS * degPerRad;                 // 4.178074e-3
inline constexpr double earthRateDegPerH = earthRateDegPerS * secondsPerHour;            // 15.041067

constexpr double degToRad(double deg) { return deg * radPerDeg; }
constexpr double radToDeg(double rad) { return rad * degPerRad; }

// Rates.
constexpr double degPerSToDegPerH(double dps) { return dps * secondsPerHour; }
constexpr double degPerHToDegPerS(double dph) { return dph / secondsPerHour; }
constexpr double radPerSToDegPerS(double rps) { return rps * degPerRad; }

// Angle random walk: 1 deg/sqrt(h) = 1/60 deg/sqrt(s), since sqrt(3600 s) = 60.
constexpr double degPerSqrtHToDegPerSqrtS(double v) { return v / 60.0; }
constexpr double degPerSqrtSToDegPerSqrtH(double v) { return v * 60.0; }

// Rate random walk: 1 deg/h/sqrt(h) = 1 / (3600 * 60) deg/s/sqrt(s).
constexpr double degPerHPerSqrtHToDegPerSPerSqrtS(double v) { return v / (secondsPerHour * 60.0); }
constexpr double degPerSPerSqrtSToDegPerHPerSqrtH(double v) { return v * secondsPerHour * 60.0; }

// Rate ramp: 1 deg/h^2 = 1 / 3600^2 deg/s^2.
constexpr double degPerH2ToDegPerS2(double v) { return v / (secondsPerHour * secondsPerHour); }
constexpr double degPerS2ToDegPerH2(double v) { return v * secondsPerHour * secondsPerHour; }

// Horizontal Earth rate seen by a level sensitive axis: A = omega_e cos(latitude) (METHOD.md section 2).
double horizontalEarthRateDegPerS(double latitudeDeg);

} // namespace northseek::units
