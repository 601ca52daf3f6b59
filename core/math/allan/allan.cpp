// The batch Allan engine: phase from rates, one tight finite-difference loop per deviation, taus spread over
// threads. Formulas: NIST SP 1065 (Riley 2008) eq. 8, 11, 14, 15, 18, 19, 25.
#include "core/math/allan/allan.h"
#include "core/math/allan/noise_id.h"
#include "core/math/huge_page_allocator.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>

// The inner loops are written with 8 independent accumulators so that they vectorize; on x86-64 GCC builds
// AVX-512 and AVX2/FMA clones next to the baseline one and picks at load time (same source, no intrinsics).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define NS_ALLAN_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define NS_ALLAN_CLONES
#endif

namespace northseek::allan {

namespace {

constexpr int lanes = 16; // two AVX-512 (four AVX2) accumulators: hides the FMA latency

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

// Adds the block a[0..len) to the running lag-1 sums (the same sums NoiseIdAccumulator::add keeps, in a
// vectorizable order).
NS_ALLAN_CLONES void addBlock(detail::Lag1Sums& s, const double* a, long len) {
    if (len <= 0)
        return;
    if (s.n == 0)
        s.first = a[0];
    else
        s.sumLag += s.last * a[0];
    double ts = 0.0, tq = 0.0, tl = 0.0;
    const long pairs = len - 1;
#pragma omp simd reduction(+ : ts, tq, tl)
    for (long i = 0; i < pairs; ++i) {
        const double v = a[i];
        ts += v;
        tq += v * v;
        tl += v * a[i + 1];
    }
    const double lastValue = a[len - 1];
    s.sum += ts + lastValue;
    s.sumSq += tq + lastValue * lastValue;
    s.sumLag += tl;
    s.last = lastValue;
    s.n += len;
}

// Noise identification of cluster size m on the phase x: cluster means z_j = (x[(j+1)m] - x[jm]) / m, and
// their first and second differences, in blocks so that each level's sums vectorize.
NS_ALLAN_CLONES detail::NoiseIdAccumulator identifyClusters(const double* x, long clusters, long m) {
    detail::NoiseIdAccumulator id;
    constexpr long block = 2048;
    double z[block], w[block], v[block];
    const double inv = 1.0 / static_cast<double>(m);
    for (long b = 0; b < clusters; b += block) {
        const long len = std::min(block, clusters - b);
        const double* xb = x + b * m;
        if (m == 1) {
            for (long j = 0; j < len; ++j)
                z[j] = xb[j + 1] - xb[j];
        } else {
            for (long j = 0; j < len; ++j)
                z[j] = (xb[(j + 1) * m] - xb[j * m]) * inv;
        }
        long nw = 0, nv = 0;
        const bool firstBlock = b == 0;
        if (!firstBlock)
            w[nw++] = z[0] - id.prev0;
        for (long j = 1; j < len; ++j)
            w[nw++] = z[j] - z[j - 1];
        const bool haveW = id.level[1].n > 0;
        if (nw > 0) {
            if (haveW)
                v[nv++] = w[0] - id.prev1;
            for (long j = 1; j < nw; ++j)
                v[nv++] = w[j] - w[j - 1];
        }
        addBlock(id.level[0], z, len);
        addBlock(id.level[1], w, nw);
        addBlock(id.level[2], v, nv);
        id.prev0 = z[len - 1];
        if (nw > 0)
            id.prev1 = w[nw - 1];
    }
    return id;
}

detail::Lag1Sums concat(const detail::Lag1Sums& p, const detail::Lag1Sums& q) {
    if (p.n == 0)
        return q;
    if (q.n == 0)
        return p;
    detail::Lag1Sums r;
    r.n = p.n + q.n;
    r.sum = p.sum + q.sum;
    r.sumSq = p.sumSq + q.sumSq;
    r.sumLag = p.sumLag + q.sumLag + p.last * q.first;
    r.first = p.first;
    r.last = q.last;
    return r;
}

// The accumulator of the cluster means of run a followed by those of run b: the difference series gain the
// terms that straddle the junction (w* = first z of b - last z of a, and the second differences around it).
detail::NoiseIdAccumulator mergeRuns(const detail::NoiseIdAccumulator& a,
                                     const detail::NoiseIdAccumulator& b) {
    if (a.level[0].n == 0)
        return b;
    if (b.level[0].n == 0)
        return a;
    detail::NoiseIdAccumulator r;
    const double wStar = b.level[0].first - a.level[0].last;
    r.level[0] = concat(a.level[0], b.level[0]);
    detail::Lag1Sums l1 = a.level[1];
    l1.add(wStar);
    r.level[1] = concat(l1, b.level[1]);
    detail::Lag1Sums l2 = a.level[2];
    if (a.level[1].n > 0)
        l2.add(wStar - a.level[1].last);
    if (b.level[1].n > 0)
        l2.add(b.level[1].first - wStar);
    r.level[2] = concat(l2, b.level[2]);
    r.prev0 = b.prev0;
    r.prev1 = r.level[1].last;
    return r;
}

NS_ALLAN_CLONES double sumRates(const double* y, long n) {
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (long i = 0; i < n; ++i)
        s += y[i];
    return s;
}

void buildPhase(const double* y, long n, double mean, double* x) {
    constexpr long block = 4096;
    long double offset = 0.0L;
    x[0] = 0.0;
    for (long b = 0; b < n; b += block) {
        const long e = std::min(n, b + block);
        double local = 0.0;
        const double base = static_cast<double>(offset);
        for (long i = b; i < e; ++i) {
            local += y[i] - mean;
            x[i + 1] = base + local;
        }
        offset += static_cast<long double>(local);
    }
}

struct RawSum {
    double sum = 0.0;
    long terms = 0;
};

// Phase x[0..n] (n+1 points, mean-removed, in units of rate * samples: tau0 is applied in the normalisation).
RawSum rawSum(Deviation kind, const double* x, long np, long m) {
    RawSum r;
    switch (kind) {
    case Deviation::OADEV:
        r.terms = np - 2 * m;
        if (r.terms > 0)
            r.sum = sumSecondDifferenceSq(x, r.terms, m);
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
            r.sum = sumModifiedSq(x, r.terms, m);
        break;
    case Deviation::OHDEV:
        r.terms = np - 3 * m;
        if (r.terms > 0)
            r.sum = sumThirdDifferenceSq(x, r.terms, m);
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
        auto at = [x, np](long i) {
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
            r.sum += sumSecondDifferenceSq(x + (lo - m), hi - lo + 1, m);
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
    // Oversampling may give a few too many: drop the interior points whose neighbours are closest (in log).
    while (static_cast<int>(g.size()) > points) {
        std::size_t best = 1;
        double bestGap = std::numeric_limits<double>::infinity();
        for (std::size_t i = 1; i + 1 < g.size(); ++i) {
            const double gap = static_cast<double>(g[i + 1]) / static_cast<double>(g[i - 1]);
            if (gap < bestGap) {
                bestGap = gap;
                best = i;
            }
        }
        g.erase(g.begin() + static_cast<std::ptrdiff_t>(best));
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

    // Phase from the mean-removed rates. The mean only needs to be close (a residual mean is a linear phase,
    // which every difference removes exactly); the running sum is kept in long double across blocks and in
    // double within a block of 4096, where the partial sums stay small, so x carries no accumulated rounding.
    const double mean = sumRates(rates, static_cast<long>(n)) / static_cast<double>(n);
    const long np = static_cast<long>(n) + 1; // phase points
    LargeVector<double> xbuf(n + 1);          // not zeroed: every element is written below
    double* const x = xbuf.data();
    buildPhase(rates, static_cast<long>(n), mean, x);

    std::vector<long> m = mIn;
    std::sort(m.begin(), m.end());
    m.erase(std::unique(m.begin(), m.end()), m.end());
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

    // Work decomposition. The phase array (20 MB for 7 h at 100 Hz) does not fit in L2, and one pass per tau
    // over it is memory-bound. So the record is cut into tiles of `tile` terms, and all small cluster sizes
    // are done tile by tile: their three (four) streams x[i], x[i+m], x[i+2m] lie within a window that stays
    // in L2, and the array comes from memory once for all of them. Larger sizes get one pass each, also in
    // tiles. Per-tile partial sums are added in tile order, so the numbers do not depend on the number of
    // threads.
    constexpr long tile = 16384;
    constexpr long smallM = 24576;
    constexpr std::size_t maxTiled = 512; // beyond that (an "all" grid) per-tile storage is not worth it
    const bool tiledKind = kind == Deviation::OADEV || kind == Deviation::OHDEV;
    const long tiles = (np + tile - 1) / tile;
    const std::size_t tiledCount = tiledKind ? std::min(count, maxTiled) : 0;
    std::size_t smallCount = 0;
    while (smallCount < tiledCount && m[smallCount] <= smallM)
        ++smallCount;
    // Noise identification in tiles for cluster sizes up to one tile (others are cheap: n / m strided reads).
    std::size_t idCount = 0;
    if (options.confidence)
        while (idCount < std::min(count, maxTiled) && m[idCount] <= tile)
            ++idCount;
    LargeVector<double> partial(tiledCount * static_cast<std::size_t>(tiles), 0.0);
    LargeVector<detail::NoiseIdAccumulator> runs(idCount * static_cast<std::size_t>(tiles));
    auto tileSum = [&](std::size_t i, long t) {
        const long terms = termsFor(m[i]);
        const long b0 = t * tile;
        const long len = std::min(tile, terms - b0);
        if (len <= 0)
            return;
        partial[i * static_cast<std::size_t>(tiles) + static_cast<std::size_t>(t)] =
            kind == Deviation::OADEV ? sumSecondDifferenceSq(x + b0, len, m[i])
                                     : sumThirdDifferenceSq(x + b0, len, m[i]);
    };
    auto tileRun = [&](std::size_t i, long t) {
        const long mi = m[i];
        const long clusters = static_cast<long>(n) / mi;
        if (clusters < detail::minClustersForNoiseId)
            return;
        const long j0 = (t * tile + mi - 1) / mi;
        const long j1 = std::min(clusters, ((t + 1) * tile + mi - 1) / mi);
        if (j1 > j0)
            runs[i * static_cast<std::size_t>(tiles) + static_cast<std::size_t>(t)] =
                identifyClusters(x + j0 * mi, j1 - j0, mi);
    };
    struct Item {
        int type; // 0: all small sizes on one tile; 1: one larger size on a group of tiles; 2: one size whole
        std::size_t a;
        long b;
    };
    std::vector<Item> items;
    constexpr long group = 8;
    for (std::size_t i = count; i-- > 0;) {
        if (i >= tiledCount)
            items.push_back({2, i, 0});
        else if (i >= smallCount)
            for (long t = 0; t < tiles; t += group)
                items.push_back({1, i, t});
    }
    if (smallCount > 0 || idCount > 0)
        for (long t = 0; t < tiles; ++t)
            items.push_back({0, 0, t});
    auto run = [&](const Item& it) {
        if (it.type == 0) {
            for (std::size_t i = 0; i < smallCount; ++i)
                tileSum(i, it.b);
            for (std::size_t i = 0; i < idCount; ++i)
                tileRun(i, it.b);
        } else if (it.type == 1) {
            for (long t = it.b; t < std::min(tiles, it.b + group); ++t)
                tileSum(it.a, t);
        } else {
            const RawSum r = rawSum(kind, x, np, m[it.a]);
            curve.terms[it.a] = r.terms;
            curve.dev[it.a] = r.sum; // normalised below
        }
    };

    unsigned threads = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                           : std::max(1u, std::thread::hardware_concurrency());
    // Below ~50 k samples the whole curve takes well under a millisecond: threads would cost more than they
    // save.
    if (n < 50000)
        threads = 1;
    threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, items.size())));
    if (threads <= 1) {
        for (const Item& it : items)
            run(it);
    } else {
        std::atomic<std::size_t> next{0};
        auto loop = [&] {
            for (std::size_t k = next++; k < items.size(); k = next++)
                run(items[k]);
        };
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t)
            pool.emplace_back(loop);
        loop();
        for (auto& th : pool)
            th.join();
    }

    for (std::size_t i = 0; i < count; ++i) {
        const long mi = m[i];
        curve.tau[i] = static_cast<double>(mi) * tau0;
        if (i < tiledCount) {
            double sum = 0.0;
            for (long t = 0; t < tiles; ++t)
                sum += partial[i * static_cast<std::size_t>(tiles) + static_cast<std::size_t>(t)];
            curve.terms[i] = termsFor(mi);
            curve.dev[i] = sum;
        }
        curve.dev[i] = detail::normalisedDeviation(kind, curve.dev[i], curve.terms[i], mi, tau0);
        if (options.confidence) {
            const long clusters = static_cast<long>(n) / mi;
            if (clusters < detail::minClustersForNoiseId)
                continue;
            if (i < idCount) {
                detail::NoiseIdAccumulator id;
                for (long t = 0; t < tiles; ++t)
                    id = mergeRuns(id,
                                   runs[i * static_cast<std::size_t>(tiles) + static_cast<std::size_t>(t)]);
                identified[i] = id.identify(kind);
            } else {
                identified[i] = identifyClusters(x, clusters, mi).identify(kind);
            }
        }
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
