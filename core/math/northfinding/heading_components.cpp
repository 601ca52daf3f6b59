// From the fitted components (c, s) and their covariance to what a HeadingEstimate reports.
#include "core/math/northfinding/estimator_internal.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/units.h"

#include <algorithm>
#include <cmath>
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

// What the amplitude says about the run: not significant (nothing measured), a wide interval, or (latitude
// known) an amplitude that misses the Earth rate there by more than 3 sigma and at least 10 %.
void addAmplitudeDiagnostics(HeadingEstimate& e, double amp, double sigma, double latitudeDeg) {
    if (amp < 2.0 * e.amplitude_sigma_dps)
        e.diagnostics.push_back(fmt("the Earth-rate amplitude (%.3g deg/h) is not significant against its "
                                    "uncertainty (%.3g deg/h): the heading is unreliable; measure longer",
                                    units::degPerSToDegPerH(amp),
                                    units::degPerSToDegPerH(e.amplitude_sigma_dps)));
    else if (sigma > 20.0)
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

} // namespace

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
    addAmplitudeDiagnostics(e, amp, sigma, latitudeDeg);
}

} // namespace northseek::northfinding
