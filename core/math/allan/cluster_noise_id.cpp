// Noise identification for the batch engine (noise_id.h): the lag-1 sums of the cluster means and their
// differences, built in blocks so that they vectorize, and joined across tiles of the record.
#include "core/math/allan/batch_internal.h"

#include <algorithm>

namespace northseek::allan::detail {

namespace {

// Adds the block a[0..len) to the running lag-1 sums (the same sums NoiseIdAccumulator::add keeps, in a
// vectorizable order).
NS_ALLAN_CLONES void addBlock(Lag1Sums& s, const double* a, long len) {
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

Lag1Sums concat(const Lag1Sums& p, const Lag1Sums& q) {
    if (p.n == 0)
        return q;
    if (q.n == 0)
        return p;
    Lag1Sums r;
    r.n = p.n + q.n;
    r.sum = p.sum + q.sum;
    r.sumSq = p.sumSq + q.sumSq;
    r.sumLag = p.sumLag + q.sumLag + p.last * q.first;
    r.first = p.first;
    r.last = q.last;
    return r;
}

} // namespace

// The cluster means, then their first and second differences, a block of 2048 at a time.
NS_ALLAN_CLONES NoiseIdAccumulator identifyClusters(const double* x, long clusters, long m) {
    NoiseIdAccumulator id;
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

// The difference series gain the terms that straddle the junction: w* = first z of b - last z of a, and the
// second differences around it.
NoiseIdAccumulator mergeRuns(const NoiseIdAccumulator& a, const NoiseIdAccumulator& b) {
    if (a.level[0].n == 0)
        return b;
    if (b.level[0].n == 0)
        return a;
    NoiseIdAccumulator r;
    const double wStar = b.level[0].first - a.level[0].last;
    r.level[0] = concat(a.level[0], b.level[0]);
    Lag1Sums l1 = a.level[1];
    l1.add(wStar);
    r.level[1] = concat(l1, b.level[1]);
    Lag1Sums l2 = a.level[2];
    if (a.level[1].n > 0)
        l2.add(wStar - a.level[1].last);
    if (b.level[1].n > 0)
        l2.add(b.level[1].first - wStar);
    r.level[2] = concat(l2, b.level[2]);
    r.prev0 = b.prev0;
    r.prev1 = r.level[1].last;
    return r;
}

} // namespace northseek::allan::detail
