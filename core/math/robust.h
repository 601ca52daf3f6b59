#pragma once
// Robust statistics shared by the fits that must survive wild readings (the table-angle fit of
// core/math/clock and the continuous estimator's angle cleaning in core/math/northfinding).
#include <algorithm>
#include <vector>

namespace northseek::robust {

// The median of v (for an even count the upper middle value, v[n/2] in sorted order); 0 for an empty v. By
// value: nth_element reorders its argument.
inline double median(std::vector<double> v) {
    if (v.empty())
        return 0.0;
    auto mid = v.begin() + static_cast<long>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

// Tukey's biweight tuning constant in robust scales: 95 % efficiency when the errors are Gaussian (Huber,
// "Robust Statistics", 1981).
inline constexpr double kBiweight = 4.685;

} // namespace northseek::robust
