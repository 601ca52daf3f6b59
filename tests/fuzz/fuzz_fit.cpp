// libFuzzer target: the one analysis path, analyze() with Method::All, on samples decoded from the bytes
// (finite and non-finite times, rates, angles, temperatures, phases, positions), once without a noise model
// and once with one decoded from the bytes. It must never crash or hang, and never call an estimate valid
// whose heading or sigma is not finite (or whose sigma is negative).
//
// Layout: byte 0 options (bit 3: equally spaced positions, 4: temperatures, 5: temperature term, 6-7: shape),
// byte 1 latitude, then five noise terms, then the shape of a synthetic run (positions, dwell length, angle
// step unless bit 3, heading, noise, bias), then edits (sample index, field, value) that overwrite any field
// with any value. The synthetic run lets the fuzzer reach valid estimates; the edits break them in every way.
#include "core/analysis/analysis.h"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

namespace {

using namespace northseek;

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz_fit: %s\n", what);
    __builtin_trap();
}

struct Bytes {
    const std::uint8_t* p;
    std::size_t n;
    std::uint8_t u8() {
        if (n == 0)
            return 0;
        --n;
        return *p++;
    }
    std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
    // A selector byte, then: a special value, 8 raw bytes (any double, NaN payloads included), or a small
    // scaled integer (the values a real run has).
    double value() {
        const std::uint8_t s = u8();
        constexpr double inf = std::numeric_limits<double>::infinity();
        switch (s % 16) {
        case 0:
            return std::numeric_limits<double>::quiet_NaN();
        case 1:
            return inf;
        case 2:
            return -inf;
        case 3:
            return 1e308;
        case 4:
            return -1e308;
        case 5:
            return std::numeric_limits<double>::denorm_min();
        case 6:
            return 0.0;
        case 7:
            return -0.0;
        case 8:
            return DBL_MAX;
        case 9:
            return 1e-300;
        case 10: {
            std::uint64_t bits = 0;
            for (int i = 0; i < 8; ++i)
                bits |= std::uint64_t(u8()) << (8 * i);
            double d;
            std::memcpy(&d, &bits, sizeof d);
            return d;
        }
        default:
            return static_cast<std::int8_t>(u8()) * std::pow(10.0, (s >> 4) - 8);
        }
    }
};

void check(const analysis::AnalysisResult& r) {
    for (const HeadingEstimate& e : r.estimates)
        if (e.valid && !(std::isfinite(e.heading_deg) && std::isfinite(e.sigma_deg) && e.sigma_deg >= 0.0))
            broken("a valid estimate with a non-finite heading or sigma");
    if (!r.error.empty() && r.error.find('\n') != std::string::npos)
        broken("an error of more than one line");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in{data, size};
    const std::uint8_t flags = in.u8();
    static const double latitudes[] = {45.0, 29.5, 0.0, 89.9, 90.0, -45.0, -89.99};
    const std::uint8_t lb = in.u8();
    const double latitude = lb < 7 * 32 ? latitudes[lb % 7] : in.value();
    // Each noise term: a datasheet-sized value (1e-3 .. 3e1 in its unit) for a first byte below 160, so that
    // the GLS path is reached often, else any value.
    auto term = [&in] {
        const std::uint8_t b = in.u8();
        return b < 160 ? (1 + b % 32) * 1e-3 * std::pow(10.0, b / 32) : in.value();
    };
    NoiseModel noise;
    noise.quantization_deg = term();
    noise.arw_deg_per_sqrt_h = term();
    noise.bias_instability_deg_per_h = term();
    noise.rrw_deg_per_h_per_sqrt_h = term();
    noise.rate_ramp_deg_per_h2 = term();

    // The synthetic run: P positions of D dwell samples (plus 3 move and 3 settle samples before each) at
    // 10 Hz, the Earth rate's horizontal part at `latitude` plus a bias and deterministic pseudo-noise.
    const int positions = 1 + in.u8() % 8;
    const int dwell = 1 + in.u16() % 300;
    const double step = (flags & 8) ? 360.0 / positions : in.value();
    const double heading = in.u8() * (360.0 / 256.0);
    const double noiseDps = (in.u8() % 8) * 2e-4;
    const double bias = static_cast<std::int8_t>(in.u8()) * 1e-4;
    const double a = 15.041 / 3600.0 * std::cos(latitude * M_PI / 180.0);
    std::vector<Sample> samples;
    std::uint32_t lcg = 12345u + flags;
    for (int p = 0; p < positions; ++p)
        for (int i = 0; i < dwell + 6; ++i) {
            Sample s;
            s.seq = samples.size();
            s.t_s = 0.1 * static_cast<double>(s.seq);
            s.table_deg = step * p;
            s.phase = i < 3 ? Phase::Move : i < 6 ? Phase::Settle : Phase::Dwell;
            s.position = p;
            lcg = lcg * 1664525u + 1013904223u;
            s.rate_dps = a * std::cos((heading - s.table_deg) * M_PI / 180.0) + bias +
                         noiseDps * (static_cast<double>(lcg >> 8) / 8388608.0 - 1.0);
            if (flags & 16)
                s.temp_c = 25.0 + 0.01 * static_cast<double>(s.seq);
            samples.push_back(s);
        }
    // Edits: whatever bytes remain.
    while (in.n >= 3 && !samples.empty()) {
        Sample& s = samples[in.u16() % samples.size()];
        const std::uint8_t field = in.u8();
        switch (field % 7) {
        case 0:
            s.t_s = in.value();
            break;
        case 1:
            s.rate_dps = in.value();
            break;
        case 2:
            s.table_deg = in.value();
            break;
        case 3:
            s.temp_c = in.value();
            break;
        case 4:
            s.phase = static_cast<Phase>(in.u8() % 4);
            break;
        case 5:
            s.position = static_cast<std::int8_t>(in.u8());
            break;
        case 6:
            samples.erase(samples.begin() + static_cast<std::ptrdiff_t>(&s - samples.data()));
            break;
        }
    }

    analysis::AnalysisOptions o;
    o.method = analysis::Method::All;
    o.latitude_deg = latitude;
    o.temperature_term = (flags & 32) != 0;
    o.shape = static_cast<analysis::RunShape>((flags >> 6) & 3);
    check(analysis::analyze(samples, o));
    o.noise = noise;
    check(analysis::analyze(samples, o));
    return 0;
}
