#pragma once
// Angle helpers in degrees, with the conventions of METHOD.md section 1: headings clockwise from true north,
// reported in [0, 360).

namespace northseek::angles {

// Wraps any finite angle to [0, 360). Non-finite input is returned unchanged (callers validate).
double wrap360(double deg);

// Wraps to [-180, 180).
double wrap180(double deg);

// Signed shortest rotation from `from` to `to`, in [-180, 180): signedDifference(350, 10) == 20.
double signedDifference(double to, double from);

// |signedDifference|, in [0, 180].
double absoluteDifference(double a, double b);

// Circular mean of two-or-more angles is not defined here on purpose: estimators average (c, s), not angles.

} // namespace northseek::angles
