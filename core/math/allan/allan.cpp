// The batch Allan engine: phase from rates, one tight finite-difference loop per deviation, taus spread over
// threads. Formulas: NIST SP 1065 (Riley 2008) eq. 8, 11, 14, 15, 18, 19, 25.
#include "core/math/allan/allan.h"
#include "core/math/allan/noise_id.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <thread>

// The inner loops are written with 8 independent accumulators so that they vectorize; on x86-64 GCC builds an
// AVX2/FMA clone next to the baseline one and picks at load time (same source, no intrinsics).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define NS_ALLAN_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define NS_ALLAN_CLONES
#endif

namespace northseek::allan {

namespace {

constexpr int lanes = 8;

// sum_{i<count} (x[i+2m] - 2 x[i+m] + x[i])^2
NS_ALLAN_CLONES double sumSecondDifferenceSq(const double* x, long count, long m) {
    const double* a = x;
    const double* b = x + m;
    const double* c = x + 2 * m;
    double acc[lanes] = {};
    long i = 0;
    for (; i + lanes <= count; i += lanes)
        for (int j = 0; j < lanes; ++j) {
            const double d = c[i + j] - 2.0 * b[i + j] + a[i + j];
            acc[j] += d * d;
        }
    double s = 0.0;
    for (; i < count; ++i) {
        const double d = c[i] - 2.0 * b[i] + a[i];
        s += d * d;
    }
    for (double v : acc)
        s += v;
    return s;
}

// sum_{i<count} (x[i+3m] - 3 x[i+2m] + 3 x[i+m] - x[i])^2
NS_ALLAN_CLONES double sumThirdDifferenceSq(const double* x, long count, long m) {
    const double* a = x;
    const double* b = x + m;
    const double* c = x + 2 * m;
    const double* e = x + 3 * m;
    double acc[lanes] = {};
    long i = 0;
    for (; i + lanes <= count; i += lanes)
        for (int j = 0; j < lanes; ++j) {
            const double d = e[i + j] - 3.0 * (c[i + j] - b[i + j]) - a[i + j];
            acc[j] += d * d;
        }
    double s = 0.0;
    for (; i < count; ++i) {
        const double d = e[i] - 3.0 * (c[i] - b[i]) - a[i];
        s += d * d;
    }
    for (double v : acc)
        s += v;
    return s;
}

// Modified Allan: sum_{j<count} (sum_{i=j}^{j+m-1} D_i)^2 with D_i = x[i+2m] - 2x[i+m] + x[i], the window sum
// kept running (W_{j+1} = W_j + D_{j+m} - D_j), exactly as the streaming engine does.
double sumModifiedSq(const double* x, long count, long m) {
    auto dAt = [x, m](long i) { return x[i + 2 * m] - 2.0 * x[i + m] + x[i]; };
    double w = 0.0;
    for (long i = 0; i < m; ++i)
        w += dAt(i);
    double s = w * w;
    for (long j = 1; j < count; ++j) {
        w += dAt(j + m - 1) - dAt(j - 1);
        s += w * w;
    }
    return s;
}

struct RawSum {
    double sum = 0.0;
    long terms = 0;
};

// Phase x[0..n] (n+1 points, mean-removed, in units of rate * samples: tau0 is applied in the normalisation).
RawSum rawSum(Deviation kind, const std::vector<double>& x, long m) {
    const long np = static_cast<long>(x.size()); // phase points
    RawSum r;
    switch (kind) {
    case Deviation::OADEV:
        r.terms = np - 2 * m;
        if (r.terms > 0)
            r.sum = sumSecondDifferenceSq(x.data(), r.terms, m);
        break;
    case Deviation::ADEV:
        r.terms = (np - 1) / m - 1;
        for (long k = 0; k < r.terms; ++k) {
            const long i = k * m;
            const double d = x[i + 2 * m] - 2.0 * x[i + m] + x[i];
            r.sum += d * d;
        }
        break;
    case Deviation::MDEV:
    case Deviation::TDEV:
        r.terms = np - 3 * m + 1;
        if (r.terms > 0)
            r.sum = sumModifiedSq(x.data(), r.terms, m);
        break;
    case Deviation::OHDEV:
        r.terms = np - 3 * m;
        if (r.terms > 0)
            r.sum = sumThirdDifferenceSq(x.data(), r.terms, m);
        break;
    case Deviation::HDEV:
        r.terms = (np - 1) / m - 2;
        for (long k = 0; k < r.terms; ++k) {
            const long i = k * m;
            const double d = x[i + 3 * m] - 3.0 * (x[i + 2 * m] - x[i + m]) - x[i];
            r.sum += d * d;
        }
        break;
    case Deviation::TOTDEV: {
        // SP 1065 eq. 25: the phase reflected about both end points, x*[-j] = 2x[0] - x[j] and
        // x*[np-1+j] = 2x[np-1] - x[np-1-j]; terms i = 1 .. np-2 (0-based).
        if (np < 3 || m > np - 1)
            break;
        r.terms = np - 2;
        auto at = [&x, np](long i) {
            if (i < 0)
                return 2.0 * x[0] - x[static_cast<std::size_t>(-i)];
            if (i > np - 1)
                return 2.0 * x[static_cast<std::size_t>(np - 1)] -
                       x[static_cast<std::size_t>(2 * (np - 1) - i)];
            return x[static_cast<std::size_t>(i)];
        };
        // Interior (no reflection needed) vectorizes like OADEV; the two ends go through `at`.
        const long lo = std::max(1L, m), hi = std::min(np - 2, np - 1 - m);
        auto slow = [&](long i) {
            const double d = at(i - m) - 2.0 * x[static_cast<std::size_t>(i)] + at(i + m);
            r.sum += d * d;
        };
        for (long i = 1; i <= std::min(lo - 1, np - 2); ++i)
            slow(i);
        if (lo <= hi)
            r.sum += sumSecondDifferenceSq(x.data() + (lo - m), hi - lo + 1, m);
        for (long i = std::max(lo, hi + 1); i <= np - 2; ++i)
            slow(i);
        break;
    }
    }
    if (r.terms < 1)
        r = {};
    return r;
}

bool isHadamard(Deviation k) {
    return k == Deviation::OHDEV || k == Deviation::HDEV;
}

} // namespace

namespace detail {

double normalisedDeviation(Deviation kind, double sum, long terms, long m, double tau0) {
    if (terms < 1)
        return std::numeric_limits<double>::quiet_NaN();
    const double mm = static_cast<double>(m);
    const double t = static_cast<double>(terms);
    switch (kind) {
    case Deviation::OADEV:
    case Deviation::ADEV:
    case Deviation::TOTDEV:
        return std::sqrt(sum / (2.0 * mm * mm * t));
    case Deviation::MDEV:
        return std::sqrt(sum / (2.0 * mm * mm * mm * mm * t));
    case Deviation::TDEV: // tau / sqrt(3) * MDEV, tau = m tau0
        return tau0 * std::sqrt(sum / (6.0 * mm * mm * t));
    case Deviation::OHDEV:
    case Deviation::HDEV:
        return std::sqrt(sum / (6.0 * mm * mm * t));
    }
    return std::numeric_limits<double>::quiet_NaN();
}

} // namespace detail

std::string_view deviationName(Deviation kind) {
    switch (kind) {
    case Deviation::OADEV:
        return "oadev";
    case Deviation::ADEV:
        return "adev";
    case Deviation::MDEV:
        return "mdev";
    case Deviation::OHDEV:
        return "ohdev";
    case Deviation::HDEV:
        return "hdev";
    case Deviation::TDEV:
        return "tdev";
    case Deviation::TOTDEV:
        return "totdev";
    }
    return "";
}

std::optional<Deviation> parseDeviation(std::string_view name) {
    for (Deviation k : {Deviation::OADEV, Deviation::ADEV, Deviation::MDEV, Deviation::OHDEV, Deviation::HDEV,
                        Deviation::TDEV, Deviation::TOTDEV})
        if (deviationName(k) == name)
            return k;
    return std::nullopt;
}

std::string_view noiseTypeName(NoiseType t) {
    switch (t) {
    case NoiseType::WhitePM:
        return "white PM (quantization)";
    case NoiseType::FlickerPM:
        return "flicker PM";
    case NoiseType::WhiteFM:
        return "white FM (angle random walk)";
    case NoiseType::FlickerFM:
        return "flicker FM (bias instability)";
    case NoiseType::RandomWalkFM:
        return "random walk FM (rate random walk)";
    case NoiseType::FlickerWalkFM:
        return "flicker walk FM";
    case NoiseType::RandomRunFM:
        return "random run FM (rate ramp)";
    }
    return "";
}

// ---------------------------------------------------------------------------------------------------------------
// Tau grids

long maxClusterSize(Deviation kind, std::size_t samples) {
    const long n = static_cast<long>(samples);
    const long needed = isHadamard(kind) ? 4 : 3; // fewest rate samples with one difference term at m = 1
    if (n < needed)
        return 0;
    return std::max(1L, n / 10);
}

std::vector<long> octaveGrid(long maxM) {
    std::vector<long> g;
    for (long m = 1; m >= 1 && m <= maxM; m *= 2)
        g.push_back(m);
    return g;
}

std::vector<long> decadeGrid(long maxM) {
    std::vector<long> g;
    for (long decade = 1; decade >= 1 && decade <= maxM; decade *= 10)
        for (long f : {1L, 2L, 4L})
            if (decade * f <= maxM)
                g.push_back(decade * f);
    return g;
}

std::vector<long> logGrid(long maxM, int points) {
    std::vector<long> g;
    if (maxM < 1 || points < 1)
        return g;
    if (points == 1 || maxM == 1)
        return {1};
    if (static_cast<long>(points) >= maxM)
        return allGrid(maxM);
    // Log-spaced values collide at small m; oversample until `points` unique integers come out.
    const double top = std::log(static_cast<double>(maxM));
    for (int tries = points; tries < 64 * points; tries += std::max(1, points / 8)) {
        g.clear();
        for (int i = 0; i < tries; ++i) {
            const long m = std::lround(std::exp(top * i / (tries - 1)));
            if (g.empty() || m > g.back())
                g.push_back(std::min(m, maxM));
        }
        if (static_cast<int>(g.size()) >= points)
            break;
    }
    return g;
}

std::vector<long> allGrid(long maxM) {
    std::vector<long> g;
    for (long m = 1; m <= maxM; ++m)
        g.push_back(m);
    return g;
}

std::optional<std::vector<long>> parseTauGrid(std::string_view spec, long maxM, std::string* error) {
    auto failWith = [error](std::string msg) -> std::optional<std::vector<long>> {
        if (error)
            *error = std::move(msg);
        return std::nullopt;
    };
    if (spec == "octave")
        return octaveGrid(maxM);
    if (spec == "decade")
        return decadeGrid(maxM);
    if (spec == "all")
        return allGrid(maxM);
    if (spec.substr(0, 4) == "log:") {
        const std::string_view num = spec.substr(4);
        int n = 0;
        const auto res = std::from_chars(num.data(), num.data() + num.size(), n);
        if (res.ec != std::errc() || res.ptr != num.data() + num.size() || n < 1 || n > 100000)
            return failWith("log:N needs a whole number of points from 1 to 100000, got '" +
                            std::string(num) + "'");
        return logGrid(maxM, n);
    }
    std::vector<long> g;
    std::size_t pos = 0;
    while (pos <= spec.size()) {
        const std::size_t comma = std::min(spec.find(',', pos), spec.size());
        const std::string_view item = spec.substr(pos, comma - pos);
        long m = 0;
        const auto res = std::from_chars(item.data(), item.data() + item.size(), m);
        if (item.empty() || res.ec != std::errc() || res.ptr != item.data() + item.size() || m < 1)
            return failWith(
                "tau grid must be octave, decade, log:N, all or a list of cluster sizes like 1,2,5,10; "
                "got '" +
                std::string(spec) + "'");
        if (m <= maxM)
            g.push_back(m);
        pos = comma + 1;
    }
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
    return g;
}

// ---------------------------------------------------------------------------------------------------------------
// Batch computation

AllanCurve allanDeviation(const double* rates, std::size_t n, double tau0, const std::vector<long>& mIn,
                          Deviation kind, const AllanOptions& options) {
    AllanCurve curve;
    curve.kind = kind;
    curve.tau0 = tau0;
    curve.samples = n;
    curve.confidenceLevel = options.confidenceLevel;
    if (n < 2 || !(tau0 > 0.0))
        return curve;

    // Phase from the mean-removed rates; long double accumulation keeps the running sum exact to ~1e-19.
    long double mean = 0.0L;
    for (std::size_t i = 0; i < n; ++i)
        mean += rates[i];
    mean /= static_cast<long double>(n);
    std::vector<double> x(n + 1);
    long double acc = 0.0L;
    x[0] = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        acc += static_cast<long double>(rates[i]) - mean;
        x[i + 1] = static_cast<double>(acc);
    }

    std::vector<long> m = mIn;
    std::sort(m.begin(), m.end());
    m.erase(std::unique(m.begin(), m.end()), m.end());
    // Keep only sizes with at least one term (checked on the count alone, cheaply, before the real work).
    const long np = static_cast<long>(n) + 1;
    auto termsFor = [&](long v) -> long {
        switch (kind) {
        case Deviation::OADEV:
            return np - 2 * v;
        case Deviation::ADEV:
            return (np - 1) / v - 1;
        case Deviation::MDEV:
        case Deviation::TDEV:
            return np - 3 * v + 1;
        case Deviation::OHDEV:
            return np - 3 * v;
        case Deviation::HDEV:
            return (np - 1) / v - 2;
        case Deviation::TOTDEV:
            return v <= np - 1 && np >= 3 ? np - 2 : 0;
        }
        return 0;
    };
    m.erase(std::remove_if(m.begin(), m.end(), [&](long v) { return v < 1 || termsFor(v) < 1; }), m.end());

    const std::size_t count = m.size();
    curve.m = m;
    curve.tau.resize(count);
    curve.dev.resize(count);
    curve.terms.resize(count);
    std::vector<std::optional<NoiseType>> identified(count);

    auto work = [&](std::size_t i) {
        const long mi = m[i];
        const RawSum r = rawSum(kind, x, mi);
        curve.tau[i] = static_cast<double>(mi) * tau0;
        curve.terms[i] = r.terms;
        curve.dev[i] = detail::normalisedDeviation(kind, r.sum, r.terms, mi, tau0);
        if (options.confidence) {
            const long clusters = static_cast<long>(n) / mi;
            if (clusters >= detail::minClustersForNoiseId) {
                detail::NoiseIdAccumulator id;
                const double inv = 1.0 / static_cast<double>(mi);
                for (long j = 0; j < clusters; ++j)
                    id.add((x[static_cast<std::size_t>((j + 1) * mi)] - x[static_cast<std::size_t>(j * mi)]) *
                           inv);
                identified[i] = id.identify(kind);
            }
        }
    };

    unsigned threads = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                           : std::max(1u, std::thread::hardware_concurrency());
    // Below ~50 k samples the whole curve takes well under a millisecond: threads would cost more than they
    // save.
    if (n < 50000)
        threads = 1;
    threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, count)));
    if (threads <= 1) {
        for (std::size_t i = 0; i < count; ++i)
            work(i);
    } else {
        // Largest m first: the per-tau cost is about the same (O(n)), but the coarse taus touch memory
        // farther apart.
        std::atomic<std::size_t> next{0};
        auto loop = [&] {
            for (std::size_t k = next++; k < count; k = next++)
                work(count - 1 - k);
        };
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t)
            pool.emplace_back(loop);
        loop();
        for (auto& th : pool)
            th.join();
    }

    if (options.confidence)
        detail::finishConfidence(curve, identified);
    return curve;
}

AllanCurve allanDeviation(const std::vector<double>& rates, double tau0, const std::vector<long>& m,
                          Deviation kind, const AllanOptions& options) {
    return allanDeviation(rates.data(), rates.size(), tau0, m, kind, options);
}

AllanCurve oadev(const std::vector<double>& r, double tau0, const std::vector<long>& m,
                 const AllanOptions& o) {
    return allanDeviation(r, tau0, m, Deviation::OADEV, o);
}
AllanCurve adev(const std::vector<double>& r, double tau0, const std::vector<long>& m,
                const AllanOptions& o) {
    return allanDeviation(r, tau0, m, Deviation::ADEV, o);
}
AllanCurve mdev(const std::vector<double>& r, double tau0, const std::vector<long>& m,
                const AllanOptions& o) {
    return allanDeviation(r, tau0, m, Deviation::MDEV, o);
}
AllanCurve ohdev(const std::vector<double>& r, double tau0, const std::vector<long>& m,
                 const AllanOptions& o) {
    return allanDeviation(r, tau0, m, Deviation::OHDEV, o);
}
AllanCurve hdev(const std::vector<double>& r, double tau0, const std::vector<long>& m,
                const AllanOptions& o) {
    return allanDeviation(r, tau0, m, Deviation::HDEV, o);
}
AllanCurve tdev(const std::vector<double>& r, double tau0, const std::vector<long>& m,
                const AllanOptions& o) {
    return allanDeviation(r, tau0, m, Deviation::TDEV, o);
}
AllanCurve totdev(const std::vector<double>& r, double tau0, const std::vector<long>& m,
                  const AllanOptions& o) {
    return allanDeviation(r, tau0, m, Deviation::TOTDEV, o);
}

} // namespace northseek::allan
