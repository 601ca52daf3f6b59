// From the fitted components (c, s) and their covariance to what a HeadingEstimate reports.
#include "core/math/northfinding/estimator_internal.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace northseek::northfinding {

using detail::fmt;
using units::radToDeg;

std::string validateLatitude(double latitudeDeg) {
    if (!std::isfinite(latitudeDeg))
        return "latitude is missing or not a number (give --latitude DEG or a '# latitude_deg:' line)";
    if (std::fabs(latitudeDeg) > kMaxAbsLatitudeDeg)
        return fmt("latitude %.3f deg is beyond +-89.9 deg: no horizontal Earth rate to measure there",
                   latitudeDeg);
    return {};
}

namespace {

// What the amplitude says about the run when it is significant: a wide interval, or (latitude known) an
// amplitude that misses the Earth rate there by more than 3 sigma and at least 10 %.
void addAmplitudeDiagnostics(HeadingEstimate& e, double amp, double sigma, double latitudeDeg) {
    if (sigma > 20.0)
        e.diagnostics.push_back(fmt("sigma %.1f deg is large: the interval is only approximate", sigma));
    if (std::isfinite(latitudeDeg)) {
        const double expected = units::horizontalEarthRateDegPerS(latitudeDeg);
        const double rel = amp / expected - 1.0;
        if (std::fabs(rel) > 0.10 && std::fabs(amp - expected) > 3.0 * e.amplitude_sigma_dps)
            e.diagnostics.push_back(
                fmt("amplitude %.0f %% ", std::fabs(rel) * 100.0) + (rel < 0.0 ? "below" : "above") +
                " the Earth rate at this latitude: check latitude, leveling or scale factor");
    }
}

// The amplitude test of METHOD.md section 3.8: refuse the heading (valid false, `error` says why) when the
// amplitude is not significantly above zero, or not the Earth rate at the given latitude beyond its noise and
// a model tolerance.
void refuseWithoutSignal(HeadingEstimate& e, double c, double s, double varC, double varS, double covCS,
                         double latitudeDeg) {
    const SignalCheck chk = checkSignal(c, s, varC, varS, covCS, latitudeDeg);
    if (chk.significant && chk.amplitudeConsistent)
        return;
    e.valid = false;
    char buf[512];
    const double ampH = units::degPerSToDegPerH(e.amplitude_dps);
    const double sigH = units::degPerSToDegPerH(e.amplitude_sigma_dps);
    if (!chk.significant)
        std::snprintf(buf, sizeof buf,
                      "no Earth-rate signal: the fitted amplitude %.3g deg/h is %.2f times its noise (%.3g "
                      "deg/h), below the %.2f that 99 %% of runs without any signal stay under; is the "
                      "sensitive axis vertical, the table not turning, the gyro saturated, or the run too "
                      "short for this gyro?",
                      ampH, chk.significance, sigH, kNoSignalThreshold);
    else
        std::snprintf(buf, sizeof buf,
                      "the fitted amplitude %.3g +- %.2g deg/h is not the Earth rate at latitude %.2f deg "
                      "(%.3g deg/h): wrong latitude or scale factor, a saturated or tilted gyro, or bias "
                      "wander between dwells posing as signal",
                      ampH, sigH, latitudeDeg,
                      units::degPerSToDegPerH(units::horizontalEarthRateDegPerS(latitudeDeg)));
    e.error = buf;
}

} // namespace

SignalCheck checkSignal(double c, double s, double varC, double varS, double covCS, double latitudeDeg) {
    SignalCheck out;
    // d^2 = (c, s) Sigma^-1 (c, s)^T; a singular Sigma (noise-free data) leaves any non-zero amplitude
    // infinitely significant.
    const double det = varC * varS - covCS * covCS;
    const double amp = std::hypot(c, s);
    if (det > 0.0) {
        const double d2 = (varS * c * c - 2.0 * covCS * c * s + varC * s * s) / det;
        out.significance = std::sqrt(std::max(0.0, d2));
    } else {
        out.significance = amp > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
    }
    out.significant = out.significance >= kNoSignalThreshold;
    if (std::isfinite(latitudeDeg) && amp > 0.0) {
        // Radial standard deviation: the (c, s) covariance projected on the direction of (c, s).
        const double radial =
            std::sqrt(std::max(0.0, c * c * varC + s * s * varS + 2.0 * c * s * covCS)) / amp;
        const double expected = units::horizontalEarthRateDegPerS(latitudeDeg);
        out.amplitudeConsistent =
            std::fabs(amp - expected) <= kAmplitudeTolerance * expected + kAmplitudeZ * radial;
    }
    return out;
}

void setHeadingFromComponents(HeadingEstimate& e, double c, double s, double varC, double varS, double covCS,
                              double latitudeDeg, double z) {
    e.c_dps = c;
    e.s_dps = s;
    e.var_c = varC;
    e.var_s = varS;
    e.cov_cs = covCS;
    const double amp = std::hypot(c, s);
    e.amplitude_dps = amp;
    e.amplitude_sigma_dps =
        amp > 0.0 ? std::sqrt(std::max(0.0, c * c * varC + s * s * varS + 2.0 * c * s * covCS)) / amp
                  : std::sqrt(0.5 * (varC + varS));
    e.heading_deg = angles::wrap360(radToDeg(std::atan2(s, c)));
    // The linearised sigma is the spread across the (c, s) vector divided by its length. Noise can stretch
    // the fitted amplitude far past the Earth rate (three dwells 20 deg apart once gave 240 deg/h for 13),
    // and the sigma then shrank with it: the heading is only as well known as the spread against the true
    // amplitude, so with the latitude known the smaller of the two divides. 180 deg: nothing known.
    double amplitudeForSigma = amp;
    if (std::isfinite(latitudeDeg))
        amplitudeForSigma = std::min(amp, units::horizontalEarthRateDegPerS(latitudeDeg));
    const double sigma =
        amplitudeForSigma > 0.0
            ? std::min(180.0,
                       radToDeg(std::sqrt(std::max(0.0, detail::headingVariance(c, s, varC, varS, covCS))) *
                                amp / amplitudeForSigma))
            : 180.0;
    e.sigma_deg = sigma;
    const double half = std::min(180.0, z * sigma);
    e.ci95_low_deg = angles::wrap360(e.heading_deg - half);
    e.ci95_high_deg =
        half >= 180.0 ? angles::wrap360(e.heading_deg + half - 1e-9) : angles::wrap360(e.heading_deg + half);
    const double ratio = amp / units::earthRateDegPerS;
    e.latitude_from_amplitude_deg =
        ratio <= 1.0 ? radToDeg(std::acos(ratio)) : std::numeric_limits<double>::quiet_NaN();
    e.latitude_deg = latitudeDeg;
    e.valid = true;
    refuseWithoutSignal(e, c, s, varC, varS, covCS, latitudeDeg);
    if (e.valid)
        addAmplitudeDiagnostics(e, amp, sigma, latitudeDeg);
}

} // namespace northseek::northfinding
