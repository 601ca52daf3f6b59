#pragma once
// Internal to the Allan engine (batch and streaming share it so both give the same answer by construction).
//
// Power-law noise identification by the lag-1 autocorrelation of the cluster averages (Riley & Greenhall
// 2004, "Power law noise identification using the lag 1 autocorrelation"): for cluster size m, average the
// rates over non-overlapping clusters of m samples, take the lag-1 autocorrelation r1, delta = r1 / (1 + r1);
// while delta >= 0.25 and d < dmax, difference the series and repeat. Then alpha = -round(2 delta) - 2 d
// (rate data). The sums are kept running (count, sum, sum of squares, sum of lag products, first and last
// value per level) so the streaming engine can do it in O(1) per cluster.
#include "core/math/allan/allan.h"

#include <optional>

namespace northseek::allan::detail {

struct Lag1Sums {
    long n = 0;
    double sum = 0.0, sumSq = 0.0, sumLag = 0.0, first = 0.0, last = 0.0;
    void add(double w) {
        if (n == 0)
            first = w;
        else
            sumLag += last * w;
        sum += w;
        sumSq += w * w;
        last = w;
        ++n;
    }
    // Lag-1 autocorrelation about the mean; NaN when undefined (fewer than 3 values or zero variance).
    double r1() const;
};

// Fewest clusters for which the lag-1 estimate is trusted (Riley: about 30); coarser taus inherit the type of
// the nearest finer tau that had enough.
inline constexpr long minClustersForNoiseId = 32;

struct NoiseIdAccumulator {
    static constexpr int levels = 3; // d = 0, 1, 2: enough for alpha down to -4 on rate data
    Lag1Sums level[levels];
    double prev0 = 0.0, prev1 = 0.0;
    void add(double z) {
        level[0].add(z);
        if (level[0].n >= 2) {
            const double w1 = z - prev0;
            level[1].add(w1);
            if (level[1].n >= 2)
                level[2].add(w1 - prev1);
            prev1 = w1;
        }
        prev0 = z;
    }
    long clusters() const { return level[0].n; }
    // nullopt when there are too few clusters; the type is clamped to what `kind` converges for.
    std::optional<NoiseType> identify(Deviation kind) const;
};

// The EDF / interval / type-inheritance step both engines finish a curve with: fills noiseType, edf, ciLow
// and ciHigh of `curve` from per-point identifications (nullopt: too few clusters at that tau).
void finishConfidence(AllanCurve& curve, const std::vector<std::optional<NoiseType>>& identified);

// Normalisation of the raw sums into the deviation: dev = sqrt(sum / (norm * terms)).
double normalisedDeviation(Deviation kind, double sum, long terms, long m, double tau0);

} // namespace northseek::allan::detail
