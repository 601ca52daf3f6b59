// The design of the N-position fit: which dwells, which drift model, and the regressor columns.
#include "core/math/northfinding/fit_internal.h"
#include "core/math/units.h"

#include <algorithm>
#include <cmath>

namespace northseek::northfinding::detail {

namespace {

int distinctAngles(const std::vector<PositionMean>& means, const std::vector<int>& use, double tol) {
    std::vector<double> seen;
    for (int i : use) {
        const double a = means[i].table_deg;
        if (std::none_of(seen.begin(), seen.end(), [&](double s) { return sameAngle(s, a, tol); }))
            seen.push_back(a);
    }
    return static_cast<int>(seen.size());
}

// The dwells not excluded, all finite, at 3 or more distinct angles.
std::string selectDwells(const std::vector<PositionMean>& means, const FitOptions& options, FitDesign& d) {
    for (int i = 0; i < static_cast<int>(means.size()); ++i)
        if (std::find(options.excluded_positions.begin(), options.excluded_positions.end(), i) ==
            options.excluded_positions.end())
            d.use.push_back(i);
    for (int i : d.use)
        if (!std::isfinite(means[i].mean_rate_dps) || !std::isfinite(means[i].table_deg))
            return "position " + std::to_string(i) + " has a non-finite mean rate or table angle";
    const int distinct = distinctAngles(means, d.use, 1e-6);
    if (distinct < 3)
        return "the fit needs dwells at 3 or more distinct table angles (got " + std::to_string(distinct) +
               (distinct == 1 ? " position only)" : ")");
    d.n = static_cast<int>(d.use.size());
    return {};
}

// DriftModel::Auto resolved as estimators.h documents it.
DriftModel resolveDrift(const FitOptions& options, int n) {
    if (options.drift != DriftModel::Auto)
        return options.drift;
    return n >= 5 && (!options.noise || options.noise->rate_ramp_deg_per_h2 > 0.0) ? DriftModel::Linear
                                                                                   : DriftModel::None;
}

// Time regressors in hours about the mean dwell mid-time keep the normal equations well scaled. The mean
// over a dwell of the quadratic term is (t_mid - tbar)^2 + duration^2 / 12 (exact for the interval mean).
void fillColumns(const std::vector<PositionMean>& means, const FitOptions& options, double tempBar,
                 FitDesign& d) {
    d.x.resize(d.n, d.p);
    d.y.resize(d.n);
    for (int r = 0; r < d.n; ++r) {
        const PositionMean& m = means[d.use[r]];
        const double th = units::degToRad(m.table_deg);
        const double th_h = (m.t_mid_s - d.tbar) / units::secondsPerHour;
        int col = 0;
        d.x(r, col++) = std::cos(th);
        d.x(r, col++) = -std::sin(th);
        d.x(r, col++) = 1.0;
        if (d.driftTerms >= 1)
            d.x(r, col++) = th_h;
        if (d.driftTerms >= 2) {
            const double d_h = m.duration_s / units::secondsPerHour;
            d.x(r, col++) = th_h * th_h + d_h * d_h / 12.0;
        }
        if (options.temperature_term)
            d.x(r, col++) = m.mean_temp_c - tempBar;
        d.y(r) = m.mean_rate_dps;
    }
}

} // namespace

std::string buildFitDesign(const std::vector<PositionMean>& means, const FitOptions& options, FitDesign& d) {
    if (std::string err = selectDwells(means, options, d); !err.empty())
        return err;
    const DriftModel drift = resolveDrift(options, d.n);
    d.driftTerms = drift == DriftModel::Linear ? 1 : drift == DriftModel::Quadratic ? 2 : 0;
    d.p = 3 + d.driftTerms + (options.temperature_term ? 1 : 0);
    if (d.n < d.p)
        return "the fit with these drift/temperature terms needs at least " + std::to_string(d.p) +
               " dwells (got " + std::to_string(d.n) + ")";
    double tempBar = 0.0;
    for (int i : d.use) {
        d.tbar += means[i].t_mid_s;
        tempBar += means[i].mean_temp_c;
    }
    d.tbar /= d.n;
    tempBar /= d.n;
    if (options.temperature_term && !std::isfinite(tempBar))
        return "temperature term requested but the stream has no temperature at every dwell";
    fillColumns(means, options, tempBar, d);
    return {};
}

} // namespace northseek::northfinding::detail
