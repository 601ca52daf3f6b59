// How the batch engine spreads one curve over the record and the threads.
//
// The phase array (20 MB for 7 h at 100 Hz) does not fit in L2, and one pass per tau over it is memory-bound.
// So the record is cut into tiles of `tile` terms, and all small cluster sizes are done tile by tile: their
// three (four) streams x[i], x[i+m], x[i+2m] (x[i+3m]) lie within a window that stays in L2, and the array
// comes from memory once for all of them. Larger sizes are done tile by tile too, all of them on a run of
// tiles: their far streams come from memory, x[i] once for all. Per-tile partial
// sums are added in tile order, so the numbers do not depend on the number of threads. Only the overlapping
// Allan and Hadamard sums are tiled; the other deviations sum each size in one whole-record pass (their
// noise identification is tiled all the same).
#include "core/math/allan/batch_internal.h"
#include "core/math/huge_page_allocator.h"
#include "core/math/parallel_for.h"

#include <algorithm>

namespace northseek::allan::detail {

namespace {

constexpr long tile = 16384;
constexpr long smallM = 24576;
constexpr std::size_t maxTiled = 512; // beyond that (an "all" grid) per-tile storage is not worth it
constexpr long group = 8;             // tiles per work item for a larger cluster size

struct Item {
    enum Type {
        SmallSizesOnTile,  // every small size (and the tiled noise identification) on tile b
        LargeSizesOnTiles, // every larger tiled size on tiles b .. b + group - 1
        WholeRecord,       // size a in one pass (rawSum)
    } type;
    std::size_t a;
    long b;
};

class TiledCurve {
public:
    TiledCurve(Deviation kind, const double* x, std::size_t n, const AllanOptions& options,
               AllanCurve& curve);
    std::vector<Item> items() const;
    void run(const Item& it);
    // Adds up the tiles and the noise-identification runs (in tile order) into curve and `identified`.
    void gather(std::vector<std::optional<NoiseType>>& identified);

private:
    std::size_t slot(std::size_t i, long t) const {
        return i * static_cast<std::size_t>(tiles_) + static_cast<std::size_t>(t);
    }
    void tileSum(std::size_t i, long t);
    void tileRun(std::size_t i, long t);

    Deviation kind_;
    const double* x_;
    std::size_t n_;
    long np_;
    bool confidence_;
    AllanCurve& curve_;
    const std::vector<long>& sizes_;
    long tiles_ = 0;
    std::size_t count_ = 0, tiledCount_ = 0, smallCount_ = 0;
    std::size_t idCount_ = 0; // sizes whose noise identification is done in tiles (m up to one tile)
    LargeVector<double> partial_;
    LargeVector<NoiseIdAccumulator> runs_;
};

TiledCurve::TiledCurve(Deviation kind, const double* x, std::size_t n, const AllanOptions& options,
                       AllanCurve& curve)
    : kind_(kind), x_(x), n_(n), np_(static_cast<long>(n) + 1), confidence_(options.confidence),
      curve_(curve), sizes_(curve.m) {
    count_ = sizes_.size();
    const bool tiledKind = kind == Deviation::OADEV || kind == Deviation::OHDEV;
    tiles_ = (np_ + tile - 1) / tile;
    tiledCount_ = tiledKind ? std::min(count_, maxTiled) : 0;
    while (smallCount_ < tiledCount_ && sizes_[smallCount_] <= smallM)
        ++smallCount_;
    // Larger sizes are cheap to identify in one pass: n / m strided reads.
    if (confidence_)
        while (idCount_ < std::min(count_, maxTiled) && sizes_[idCount_] <= tile)
            ++idCount_;
    partial_ = LargeVector<double>(tiledCount_ * static_cast<std::size_t>(tiles_), 0.0);
    runs_ = LargeVector<NoiseIdAccumulator>(idCount_ * static_cast<std::size_t>(tiles_));
}

// The whole-record sizes first: they are the longest items, so the threads end together.
std::vector<Item> TiledCurve::items() const {
    std::vector<Item> items;
    for (std::size_t i = count_; i-- > tiledCount_;)
        items.push_back({Item::WholeRecord, i, 0});
    if (tiledCount_ > smallCount_)
        for (long t = 0; t < tiles_; t += group)
            items.push_back({Item::LargeSizesOnTiles, 0, t});
    if (smallCount_ > 0 || idCount_ > 0)
        for (long t = 0; t < tiles_; ++t)
            items.push_back({Item::SmallSizesOnTile, 0, t});
    return items;
}

void TiledCurve::tileSum(std::size_t i, long t) {
    const long terms = termCount(kind_, np_, sizes_[i]);
    const long b0 = t * tile;
    const long len = std::min(tile, terms - b0);
    if (len <= 0)
        return;
    partial_[slot(i, t)] = kind_ == Deviation::OADEV ? sumSecondDifferenceSq(x_ + b0, len, sizes_[i])
                                                     : sumThirdDifferenceSq(x_ + b0, len, sizes_[i]);
}

// The clusters that start in tile t.
void TiledCurve::tileRun(std::size_t i, long t) {
    const long mi = sizes_[i];
    const long clusters = static_cast<long>(n_) / mi;
    if (clusters < minClustersForNoiseId)
        return;
    const long j0 = (t * tile + mi - 1) / mi;
    const long j1 = std::min(clusters, ((t + 1) * tile + mi - 1) / mi);
    if (j1 > j0)
        runs_[slot(i, t)] = identifyClusters(x_ + j0 * mi, j1 - j0, mi);
}

void TiledCurve::run(const Item& it) {
    switch (it.type) {
    case Item::SmallSizesOnTile:
        for (std::size_t i = 0; i < smallCount_; ++i)
            tileSum(i, it.b);
        for (std::size_t i = 0; i < idCount_; ++i)
            tileRun(i, it.b);
        break;
    case Item::LargeSizesOnTiles:
        // Tile by tile, all the larger sizes: their x[i + m], x[i + 2m] (x[i + 3m]) streams come from
        // memory, but x[i] of the tile is read once for all of them and stays in cache.
        for (long t = it.b; t < std::min(tiles_, it.b + group); ++t)
            for (std::size_t i = smallCount_; i < tiledCount_; ++i)
                tileSum(i, t);
        break;
    case Item::WholeRecord: {
        const RawSum r = rawSum(kind_, x_, np_, sizes_[it.a]);
        curve_.terms[it.a] = r.terms;
        curve_.dev[it.a] = r.sum;
        break;
    }
    }
}

void TiledCurve::gather(std::vector<std::optional<NoiseType>>& identified) {
    for (std::size_t i = 0; i < count_; ++i) {
        const long mi = sizes_[i];
        if (i < tiledCount_) {
            double sum = 0.0;
            for (long t = 0; t < tiles_; ++t)
                sum += partial_[slot(i, t)];
            curve_.terms[i] = termCount(kind_, np_, mi);
            curve_.dev[i] = sum;
        }
        if (!confidence_)
            continue;
        const long clusters = static_cast<long>(n_) / mi;
        if (clusters < minClustersForNoiseId)
            continue;
        if (i < idCount_) {
            NoiseIdAccumulator id;
            for (long t = 0; t < tiles_; ++t)
                id = mergeRuns(id, runs_[slot(i, t)]);
            identified[i] = id.identify(kind_);
        } else {
            identified[i] = identifyClusters(x_, clusters, mi).identify(kind_);
        }
    }
}

} // namespace

void computeRawCurve(Deviation kind, const double* x, std::size_t n, const AllanOptions& options,
                     AllanCurve& curve, std::vector<std::optional<NoiseType>>& identified) {
    TiledCurve work(kind, x, n, options, curve);
    const std::vector<Item> items = work.items();
    unsigned threads = options.threads > 0 ? static_cast<unsigned>(options.threads) : hardwareThreads();
    // Below ~50 k samples the whole curve takes well under a millisecond: threads would cost more than they
    // save.
    if (n < 50000)
        threads = 1;
    parallelFor(items.size(), threads, [&](std::size_t k) { work.run(items[k]); });
    work.gather(identified);
}

} // namespace northseek::allan::detail
