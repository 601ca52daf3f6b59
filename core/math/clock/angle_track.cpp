#include "core/math/clock/angle_track.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace northseek::clock {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

ReplyTimer::ReplyTimer(std::size_t window, Split split)
    : window_(std::max<std::size_t>(window, 1)), split_(split) {}

double ReplyTimer::readingHostS(double sentS, double receivedS) {
    if (!std::isfinite(sentS) || !std::isfinite(receivedS) || receivedS < sentS)
        return nan;
    rtts_.push_back(receivedS - sentS);
    if (rtts_.size() > window_)
        rtts_.pop_front();
    return sentS + 0.5 * (split_ == Split::Midpoint ? receivedS - sentS : minRoundTripS());
}

double ReplyTimer::minRoundTripS() const {
    return rtts_.empty() ? nan : *std::min_element(rtts_.begin(), rtts_.end());
}

AngleTrack::AngleTrack(double maxGapS) : maxGapS_(maxGapS > 0.0 ? maxGapS : 2.0) {}

void AngleTrack::clear() {
    pts_.clear();
    fitCache_.valid = false;
}

bool AngleTrack::add(double tS, double deg, double timeUncS) {
    if (!std::isfinite(tS) || !std::isfinite(deg))
        return false;
    // Replies come one after another, so a reading placed before the previous ones means those were placed
    // too late (the clock model has learnt since): the newer placement wins.
    while (!pts_.empty() && !(tS > pts_.back().t))
        pts_.pop_back();
    double unwrapped = deg;
    if (!pts_.empty()) {
        const Point& last = pts_.back();
        double predicted = last.deg;
        const double rate = lastRateDps();
        if (std::isfinite(rate) && tS - last.t <= maxGapS_)
            predicted += rate * (tS - last.t);
        unwrapped = deg + 360.0 * std::round((predicted - deg) / 360.0);
    }
    pts_.push_back({tS, unwrapped, timeUncS});
    ++count_;
    return true;
}

std::optional<double> AngleTrack::angleAt(double tS) const {
    if (pts_.empty() || !std::isfinite(tS) || tS < pts_.front().t || tS > pts_.back().t)
        return std::nullopt;
    auto hi =
        std::lower_bound(pts_.begin(), pts_.end(), tS, [](const Point& p, double v) { return p.t < v; });
    if (hi->t == tS)
        return hi->deg;
    const Point& b = *hi;
    const Point& a = *(hi - 1);
    if (b.t - a.t > maxGapS_)
        return std::nullopt;
    return a.deg + (b.deg - a.deg) * (tS - a.t) / (b.t - a.t);
}

std::optional<LocalAngleFit> AngleTrack::fittedAt(double tS, double halfWindowS, double maxHalfWindowS,
                                                  std::size_t minEachSide) const {
    if (pts_.empty() || !std::isfinite(tS) || !(halfWindowS > 0.0))
        return std::nullopt;
    maxHalfWindowS = std::max(maxHalfWindowS, halfWindowS);
    minEachSide = std::max<std::size_t>(minEachSide, 1);
    const auto byTime = [](const Point& p, double v) { return p.t < v; };
    // [mid, end) the readings after tS, [begin, mid) those at or before it.
    const auto mid =
        std::upper_bound(pts_.begin(), pts_.end(), tS, [](double v, const Point& p) { return v < p.t; });
    const std::size_t after = static_cast<std::size_t>(pts_.end() - mid);
    const std::size_t before = static_cast<std::size_t>(mid - pts_.begin());
    if (after < minEachSide || before < minEachSide)
        return std::nullopt;
    // Each side: halfWindowS, or out to its minEachSide-th reading when that is further.
    const double right = std::max(tS + halfWindowS, (mid + static_cast<long>(minEachSide) - 1)->t);
    const double left = std::min(tS - halfWindowS, (mid - static_cast<long>(minEachSide))->t);
    if (right > tS + maxHalfWindowS || left < tS - maxHalfWindowS || pts_.back().t < right)
        return std::nullopt;
    const auto lo = std::lower_bound(pts_.begin(), mid, left, byTime);
    const auto hi =
        std::upper_bound(mid, pts_.end(), right, [](double v, const Point& p) { return v < p.t; });
    const std::size_t count = static_cast<std::size_t>(hi - lo);
    if (fitCache_.valid && count > 0 && fitCache_.n == count && fitCache_.first == lo->t &&
        fitCache_.last == (hi - 1)->t) {
        LocalAngleFit f = fitCache_.fit;
        const double x = tS - fitCache_.t0;
        f.deg += f.rateDps * x + 0.5 * f.accelDps2 * x * x;
        f.rateDps += f.accelDps2 * x;
        return f;
    }
    std::vector<double> t, deg, unc;
    t.reserve(static_cast<std::size_t>(hi - lo));
    deg.reserve(t.capacity());
    unc.reserve(t.capacity());
    for (auto it = lo; it != hi; ++it) {
        if (it != lo && it->t - (it - 1)->t > maxGapS_)
            return std::nullopt; // the link was down inside the window: no curve across it
        t.push_back(it->t);
        deg.push_back(it->deg);
        unc.push_back(it->unc);
    }
    // The fit itself needs fewer on each side with weight: the window was widened for readings, good or not.
    const std::optional<LocalAngleFit> f = fitLocalAngle(t.data(), deg.data(), unc.data(), t.size(), tS,
                                                         std::max<std::size_t>(2, minEachSide / 4));
    fitCache_.valid = f.has_value();
    if (f) {
        fitCache_.first = t.front();
        fitCache_.last = t.back();
        fitCache_.n = t.size();
        fitCache_.t0 = tS;
        fitCache_.fit = *f;
    }
    return f;
}

std::optional<double> AngleTrack::extrapolate(double tS, double aheadS) const {
    if (pts_.empty() || !std::isfinite(tS) || tS < pts_.front().t)
        return std::nullopt;
    // The reading at or before tS, and the rate that ends at it.
    auto hi =
        std::upper_bound(pts_.begin(), pts_.end(), tS, [](double v, const Point& p) { return v < p.t; });
    const Point& a = *(hi - 1);
    if (tS - a.t > aheadS)
        return std::nullopt;
    // From the readings of the last few seconds up to it, robustly: the median of their consecutive steps'
    // rates, and the median of their angles carried to a.t at that rate. Ten seconds ahead of a reading (a
    // host stall at --accel 200) on the rate of the last two, or from a last reading that is itself off,
    // were degrees to tens of degrees wrong for every sample of the hole.
    const auto k = static_cast<std::size_t>(hi - 1 - pts_.begin());
    std::size_t j = k;
    while (j > 0 && k - j < 32 && a.t - pts_[j - 1].t <= kRobustBaselineS &&
           pts_[j].t - pts_[j - 1].t <= maxGapS_)
        --j;
    if (k - j < 4) {
        const double rate = rateEndingAt(k);
        return a.deg + (std::isfinite(rate) ? rate : 0.0) * (tS - a.t);
    }
    std::vector<double> v;
    for (std::size_t i = j + 1; i <= k; ++i)
        if (pts_[i].t > pts_[i - 1].t)
            v.push_back((pts_[i].deg - pts_[i - 1].deg) / (pts_[i].t - pts_[i - 1].t));
    auto median = [](std::vector<double>& x) {
        auto mid = x.begin() + static_cast<long>(x.size() / 2);
        std::nth_element(x.begin(), mid, x.end());
        return *mid;
    };
    if (v.empty())
        return a.deg;
    const double rate = median(v);
    v.clear();
    for (std::size_t i = j; i <= k; ++i)
        v.push_back(pts_[i].deg + rate * (a.t - pts_[i].t));
    return median(v) + rate * (tS - a.t);
}

double AngleTrack::lastTimeS() const {
    return pts_.empty() ? nan : pts_.back().t;
}

double AngleTrack::lastRateDps() const {
    return pts_.empty() ? nan : rateEndingAt(pts_.size() - 1);
}

// Over a baseline of at least baselineS (or all there is) ending at reading k: two readings a few
// milliseconds apart, each placed with its own timing error, can say 150 deg/s of a table turning at 30, and
// a rate that wrong unwraps the next reading by whole turns.
double AngleTrack::rateEndingAt(std::size_t k) const {
    if (k == 0 || k >= pts_.size() || pts_[k].t - pts_[k - 1].t > maxGapS_)
        return nan;
    const Point& b = pts_[k];
    std::size_t i = k - 1;
    while (i > 0 && b.t - pts_[i].t < baselineS && pts_[i].t - pts_[i - 1].t <= maxGapS_)
        --i;
    return (b.deg - pts_[i].deg) / (b.t - pts_[i].t);
}

void AngleTrack::dropBefore(double tS) {
    while (pts_.size() > 2 && pts_[1].t <= tS)
        pts_.pop_front();
}

} // namespace northseek::clock
