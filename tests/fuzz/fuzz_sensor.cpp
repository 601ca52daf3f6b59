// libFuzzer target: the sensor file reader (emulators::sensorSpecFromJson, the bytes entry behind --sensor
// and
// --sim-sensor). Whatever the bytes: no crash, no hang, a refusal of one line; a spec it accepts has finite
// terms, passes validateSensorSpec, and its noise model can weigh a fit (analyze, Method::Fit, on a small
// synthetic four-position run) without crashing or yielding a valid estimate with a non-finite heading/sigma
// (issue #14: a bias instability of 1e200 once passed validation and crashed the fit).
#include "core/analysis/analysis.h"
#include "core/io/emulators/simulated_bench.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz_sensor: %s\n", what);
    __builtin_trap();
}

// Four dwells of 50 samples at 10 Hz, Earth rate at 45 deg latitude, heading 30 deg, a little deterministic
// noise: enough for the fit to have something to weigh.
const std::vector<northseek::Sample>& fourPositions() {
    static const std::vector<northseek::Sample> s = [] {
        std::vector<northseek::Sample> v;
        const double a = 15.041 / 3600.0 * std::cos(45.0 * M_PI / 180.0);
        for (int p = 0; p < 4; ++p)
            for (int i = 0; i < 50; ++i) {
                northseek::Sample x;
                x.t_s = (p * 50 + i) * 0.1;
                x.table_deg = 90.0 * p;
                x.rate_dps = a * std::cos((30.0 - x.table_deg) * M_PI / 180.0) + 1e-4 * std::sin(i * 1.7 + p);
                x.phase = northseek::Phase::Dwell;
                x.position = p;
                x.seq = static_cast<std::uint64_t>(p * 50 + i);
                v.push_back(x);
            }
        return v;
    }();
    return s;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace northseek;
    QString error;
    const auto spec = emulators::sensorSpecFromJson(
        QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)), &error);
    if (!spec) {
        if (error.isEmpty() || error.contains(QLatin1Char('\n')))
            broken("a refusal without exactly one line of message");
        return 0;
    }
    if (!validateSensorSpec(*spec).empty())
        broken("an accepted spec that validateSensorSpec refuses");
    const NoiseModel& n = spec->noise;
    for (double v : {n.quantization_deg, n.arw_deg_per_sqrt_h, n.bias_instability_deg_per_h,
                     n.rrw_deg_per_h_per_sqrt_h, n.rate_ramp_deg_per_h2, spec->rate_hz})
        if (!std::isfinite(v))
            broken("an accepted spec with a non-finite term");
    analysis::AnalysisOptions o;
    o.method = analysis::Method::Fit;
    o.latitude_deg = 45.0;
    o.noise = n;
    const analysis::AnalysisResult r = analysis::analyze(fourPositions(), o);
    for (const HeadingEstimate& e : r.estimates)
        if (e.valid && !(std::isfinite(e.heading_deg) && std::isfinite(e.sigma_deg)))
            broken("a valid estimate with a non-finite heading or sigma");
    return 0;
}
