#include "widgets/plots/rate_angle_plot.h"
#include "core/math/angles.h"
#include "widgets/plots/plot_internal.h"

#include "core/math/units.h"

#include <QFontMetricsF>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace northseek::widgets {

namespace {
constexpr double kZ95 = 1.959964; // two-sided 95 % normal quantile
} // namespace

struct RateAnglePlot::Impl {
    QCPAxisRect *main = nullptr, *resid = nullptr;
    QCPGraph *raw = nullptr, *means = nullptr, *fit = nullptr, *residuals = nullptr, *zero = nullptr;
    QCPErrorBars *meanErr = nullptr, *residErr = nullptr;
    std::vector<PositionMean> positions;
    // The y gyro of a three-axis IMU: its dwell means, sinusoid and residuals (empty: a single-axis
    // estimate).
    QCPGraph *meansY = nullptr, *fitY = nullptr, *residualsY = nullptr;
    QCPErrorBars *meanErrY = nullptr, *residErrY = nullptr;
    std::vector<PositionMean> positionsY;
    bool hasY = false;
    // Raw scatter, thinned: every `stride`-th accepted sample is kept; the stride doubles when full.
    std::vector<std::pair<double, double>> rawPts;
    std::size_t rawSeen = 0, stride = 1;
};

RateAnglePlot::RateAnglePlot(QWidget* parent) : PlotWidget(parent), d_(std::make_unique<Impl>()) {
    QCustomPlot* p = customPlot();
    Impl& d = *d_;
    d.main = p->axisRect();
    d.resid = new QCPAxisRect(p);
    p->plotLayout()->addElement(1, 0, d.resid);
    p->plotLayout()->setRowStretchFactor(0, 3.0);
    p->plotLayout()->setRowStretchFactor(1, 1.3);
    auto* group = new QCPMarginGroup(p);
    d.main->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    d.resid->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    for (QCPAxis* a : d.resid->axes())
        a->setLayer(QStringLiteral("axes"));
    for (QCPAxis* a : d.resid->axes())
        a->grid()->setLayer(QStringLiteral("grid"));

    QSharedPointer<QCPAxisTickerFixed> ticker(new QCPAxisTickerFixed);
    ticker->setTickStep(45.0);
    ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    for (QCPAxisRect* r : {d.main, d.resid}) {
        r->axis(QCPAxis::atBottom)->setTicker(ticker);
        r->axis(QCPAxis::atBottom)->setRange(-5.0, 365.0);
    }
    d.main->axis(QCPAxis::atBottom)->setTickLabels(false);
    d.resid->axis(QCPAxis::atLeft)->ticker()->setTickCount(3);

    QCPAxis* x = d.main->axis(QCPAxis::atBottom);
    QCPAxis* y = d.main->axis(QCPAxis::atLeft);
    d.raw = p->addGraph(x, y);
    d.raw->setLineStyle(QCPGraph::lsNone);
    d.fit = p->addGraph(x, y);
    d.means = p->addGraph(x, y);
    d.means->setLineStyle(QCPGraph::lsNone);
    d.meanErr = new QCPErrorBars(x, y);
    d.meanErr->setDataPlottable(d.means);
    d.meanErr->removeFromLegend();
    d.fitY = p->addGraph(x, y);
    d.meansY = p->addGraph(x, y);
    d.meansY->setLineStyle(QCPGraph::lsNone);
    d.meanErrY = new QCPErrorBars(x, y);
    d.meanErrY->setDataPlottable(d.meansY);
    d.meanErrY->removeFromLegend();
    d.fitY->removeFromLegend();
    d.meansY->removeFromLegend();
    QCPAxis* rx = d.resid->axis(QCPAxis::atBottom);
    QCPAxis* ry = d.resid->axis(QCPAxis::atLeft);
    d.zero = p->addGraph(rx, ry);
    d.zero->setData(QVector<double>{-5.0, 365.0}, QVector<double>{0.0, 0.0});
    d.zero->removeFromLegend();
    d.residuals = p->addGraph(rx, ry);
    d.residuals->setLineStyle(QCPGraph::lsNone);
    d.residuals->removeFromLegend();
    d.residErr = new QCPErrorBars(rx, ry);
    d.residErr->setDataPlottable(d.residuals);
    d.residErr->removeFromLegend();
    d.residualsY = p->addGraph(rx, ry);
    d.residualsY->setLineStyle(QCPGraph::lsNone);
    d.residualsY->removeFromLegend();
    d.residErrY = new QCPErrorBars(rx, ry);
    d.residErrY->setDataPlottable(d.residualsY);
    d.residErrY->removeFromLegend();
    d.raw->removeFromLegend();

    detail::placeLegendAbove(p, 3, QMargins(4, 2, 4, 2));
    retranslate();
    restyle();
    rebuild();
}

RateAnglePlot::~RateAnglePlot() = default;

void RateAnglePlot::retranslate() {
    const QString unit = unit_ == RateUnit::DegPerHour ? tr("°/h") : tr("°/s");
    d_->main->axis(QCPAxis::atLeft)->setLabel(tr("Mean rate (%1)").arg(unit));
    d_->resid->axis(QCPAxis::atLeft)->setLabel(tr("Residual (%1)").arg(unit));
    d_->resid->axis(QCPAxis::atBottom)->setLabel(tr("Table angle (°)"));
    d_->raw->setName(tr("Raw dwell samples"));
    // With two axes every entry says its axis.
    d_->means->setName(d_->hasY ? tr("x: mean ± 95 %") : tr("Position mean ± 95 %"));
    d_->fit->setName(d_->hasY ? tr("x: fitted sinusoid") : tr("Fitted sinusoid"));
    d_->meansY->setName(tr("y: mean ± 95 %"));
    d_->fitY->setName(tr("y: fitted sinusoid"));
}

void RateAnglePlot::prepareData(int widthPx) {
    (void)widthPx;
    const QString unit = unit_ == RateUnit::DegPerHour ? tr("°/h") : tr("°/s");
    // Longest first; the unit alone always fits.
    const QStringList mean = {tr("Mean rate (%1)").arg(unit), tr("Rate (%1)").arg(unit), unit};
    const QStringList resid = {tr("Residual (%1)").arg(unit), tr("Resid. (%1)").arg(unit), unit};
    auto fit = [](QCPAxisRect* r, const QStringList& titles) {
        QCPAxis* a = r->axis(QCPAxis::atLeft);
        const QFontMetricsF fm(a->labelFont());
        const double room = r->outerRect().height() - 4.0; // the rotated title runs along the rect's height
        for (const QString& t : titles)
            if (fm.horizontalAdvance(t) <= room || &t == &titles.last()) {
                a->setLabel(t);
                return;
            }
    };
    fit(d_->main, mean);
    fit(d_->resid, resid);
}

QString RateAnglePlot::residualAxisTitle() const {
    return d_->resid->axis(QCPAxis::atLeft)->label();
}
QString RateAnglePlot::meanAxisTitle() const {
    return d_->main->axis(QCPAxis::atLeft)->label();
}

void RateAnglePlot::applyColors(const PlotColors& c) {
    QCustomPlot* p = customPlot();
    detail::styleAxisRect(d_->main, c, font());
    detail::styleAxisRect(d_->resid, c, font());
    detail::styleLegend(p->legend, c, font());
    QColor rawColour = c.raw;
    rawColour.setAlpha(110);
    d_->raw->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, rawColour, rawColour, 2.5));
    d_->raw->setPen(detail::pen(rawColour, 1));
    d_->means->setPen(detail::pen(c.measured, 1.5));
    d_->means->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, c.measured, c.background, 7));
    d_->meanErr->setPen(detail::pen(c.measured, 1.5));
    d_->fit->setPen(detail::pen(c.fit, 2.0));
    d_->residuals->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, c.measured, c.background, 6));
    d_->residErr->setPen(detail::pen(c.measured, 1.2));
    d_->zero->setPen(detail::pen(c.fit, 1.2, Qt::DashLine));
    d_->meansY->setPen(detail::pen(c.filteredY, 1.5));
    d_->meansY->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, c.filteredY, c.background, 7));
    d_->meanErrY->setPen(detail::pen(c.filteredY, 1.5));
    d_->fitY->setPen(detail::pen(c.filteredY, 2.0, Qt::DashLine));
    d_->residualsY->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, c.filteredY, c.background, 6));
    d_->residErrY->setPen(detail::pen(c.filteredY, 1.2));
}

void RateAnglePlot::setPositionMeans(const std::vector<PositionMean>& means) {
    d_->positions = means;
    rebuild();
}

void RateAnglePlot::setFit(double headingDeg, double amplitudeDps, double biasDps) {
    if (!std::isfinite(headingDeg) || !std::isfinite(amplitudeDps) || !std::isfinite(biasDps)) {
        clearFit();
        return;
    }
    hasFit_ = true;
    headingDeg_ = headingDeg;
    amplitudeDps_ = amplitudeDps;
    biasDps_ = biasDps;
    rebuild();
}

void RateAnglePlot::clearFit() {
    hasFit_ = false;
    rebuild();
}

void RateAnglePlot::setEstimate(const HeadingEstimate& e) {
    d_->positions = e.positions;
    hasFit_ = e.valid && std::isfinite(e.heading_deg) && std::isfinite(e.amplitude_dps);
    // A three-axis estimate: the y axis' own part of the joint fit (axis_estimates; x is `positions`).
    const bool hadY = d_->hasY;
    d_->hasY = false;
    d_->positionsY.clear();
    for (const AxisEstimate& a : e.axis_estimates)
        if (a.axis == "y" && !a.positions.empty()) {
            d_->hasY = true;
            d_->positionsY = a.positions;
            yAzimuthDeg_ = a.azimuth_deg;
            yBiasDps_ = std::isfinite(a.bias_dps) ? a.bias_dps : 0.0;
        }
    if (hasFit_) {
        headingDeg_ = e.heading_deg;
        amplitudeDps_ = e.amplitude_dps;
        biasDps_ = std::isfinite(e.bias_dps) ? e.bias_dps : 0.0;
        // The joint fit's (c, s) is the sinusoid in the data; a levelled heading is moved off it by the tilt
        // correction (METHOD.md section 3.11), so the curves follow (c, s) whenever the estimate has them.
        const bool components = !e.axis_estimates.empty() || e.tilt.applied;
        const double amp = std::hypot(e.c_dps, e.s_dps);
        if (components && std::isfinite(amp) && amp > 0.0) {
            headingDeg_ = units::radToDeg(std::atan2(e.s_dps, e.c_dps));
            amplitudeDps_ = amp;
        }
    }
    if (hadY != d_->hasY)
        retranslate();
    rebuild();
}

int RateAnglePlot::axisCount() const {
    return d_->hasY ? 2 : 1;
}

std::size_t RateAnglePlot::positionCount(int axis) const {
    return axis == 0 ? d_->positions.size() : axis == 1 ? d_->positionsY.size() : 0;
}

double RateAnglePlot::modelYDps(double tableDeg) const {
    if (!hasFit_ || !d_->hasY)
        return 0.0;
    return amplitudeDps_ * std::cos(units::degToRad(headingDeg_ + tableDeg + yAzimuthDeg_)) + yBiasDps_;
}

double RateAnglePlot::modelDps(double tableDeg) const {
    if (!hasFit_)
        return 0.0;
    return amplitudeDps_ * std::cos(units::degToRad(headingDeg_ + tableDeg)) + biasDps_;
}

void RateAnglePlot::appendRawSamples(const std::vector<Sample>& samples) {
    appendRawSamples(samples.data(), samples.size());
}

void RateAnglePlot::appendRawSamples(const Sample* s, std::size_t n) {
    Impl& d = *d_;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(s[i].phase == Phase::Dwell || s[i].phase == Phase::Unknown) || !std::isfinite(s[i].table_deg) ||
            !std::isfinite(s[i].rate_dps))
            continue;
        if (d.rawSeen++ % d.stride != 0)
            continue;
        d.rawPts.emplace_back(angles::wrap360(s[i].table_deg), s[i].rate_dps);
        if (d.rawPts.size() >= maxRawPoints) {
            // Keep every other point: the same as having sampled with twice the stride from the start.
            std::size_t w = 0;
            for (std::size_t r = 0; r < d.rawPts.size(); r += 2)
                d.rawPts[w++] = d.rawPts[r];
            d.rawPts.resize(w);
            d.stride *= 2;
        }
    }
    if (rawVisible_)
        rebuild();
}

void RateAnglePlot::setRawPointsVisible(bool visible) {
    rawVisible_ = visible;
    rebuild();
}

std::size_t RateAnglePlot::rawPointCount() const {
    return d_->rawPts.size();
}
std::size_t RateAnglePlot::positionCount() const {
    return d_->positions.size();
}

void RateAnglePlot::setRateUnit(RateUnit unit) {
    unit_ = unit;
    retranslate();
    rebuild();
}

void RateAnglePlot::clear() {
    d_->positions.clear();
    d_->positionsY.clear();
    if (d_->hasY) {
        d_->hasY = false;
        retranslate();
    }
    d_->rawPts.clear();
    d_->rawSeen = 0;
    d_->stride = 1;
    hasFit_ = false;
    rebuild();
}

std::pair<double, double> RateAnglePlot::rateAxisRange() const {
    const QCPRange r = d_->main->axis(QCPAxis::atLeft)->range();
    return {r.lower, r.upper};
}

void RateAnglePlot::rebuild() {
    Impl& d = *d_;
    const double k = unit_ == RateUnit::DegPerHour ? 3600.0 : 1.0;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, rlo = 0.0, rhi = 0.0;

    // One axis' means with their 95 % bars and residuals against its model, sorted by table angle.
    const auto drawAxis = [&](const std::vector<PositionMean>& positions, auto model, QCPGraph* means,
                              QCPErrorBars* meanErr, QCPGraph* residuals, QCPErrorBars* residErr) {
        std::vector<PositionMean> pos = positions;
        for (PositionMean& m : pos)
            m.table_deg = angles::wrap360(m.table_deg);
        std::stable_sort(pos.begin(), pos.end(), [](const PositionMean& a, const PositionMean& b) {
            return a.table_deg < b.table_deg;
        });
        QVector<double> key, val, err, rval;
        for (const PositionMean& m : pos) {
            if (!std::isfinite(m.mean_rate_dps))
                continue;
            const double e = std::isfinite(m.sem_dps) ? kZ95 * m.sem_dps * k : 0.0;
            const double resid = hasFit_ ? m.mean_rate_dps - model(m.table_deg) : m.residual_dps;
            key.push_back(m.table_deg);
            val.push_back(m.mean_rate_dps * k);
            err.push_back(e);
            rval.push_back(resid * k);
            lo = std::min(lo, m.mean_rate_dps * k - e);
            hi = std::max(hi, m.mean_rate_dps * k + e);
            rlo = std::min(rlo, resid * k - e);
            rhi = std::max(rhi, resid * k + e);
        }
        means->setData(key, val, true);
        meanErr->setData(err);
        residuals->setData(key, rval, true);
        residErr->setData(err);
        if (key.isEmpty())
            means->removeFromLegend();
        else
            means->addToLegend();
        return !key.isEmpty();
    };
    drawAxis(
        d.positions, [this](double a) { return modelDps(a); }, d.means, d.meanErr, d.residuals, d.residErr);
    drawAxis(
        d.hasY ? d.positionsY : std::vector<PositionMean>{}, [this](double a) { return modelYDps(a); },
        d.meansY, d.meanErrY, d.residualsY, d.residErrY);
    if (hasFit_ && d.hasY) {
        QVector<double> fk, fv;
        for (int a = -5; a <= 365; ++a) {
            fk.push_back(a);
            fv.push_back(modelYDps(a) * k);
        }
        d.fitY->setData(fk, fv, true);
        d.fitY->addToLegend();
        lo = std::min(lo, (yBiasDps_ - std::fabs(amplitudeDps_)) * k);
        hi = std::max(hi, (yBiasDps_ + std::fabs(amplitudeDps_)) * k);
    } else {
        d.fitY->data()->clear();
        d.fitY->removeFromLegend();
    }

    if (hasFit_) {
        QVector<double> fk, fv;
        for (int a = -5; a <= 365; ++a) {
            fk.push_back(a);
            fv.push_back(modelDps(a) * k);
        }
        d.fit->setData(fk, fv, true);
        d.fit->addToLegend();
        lo = std::min(lo, (biasDps_ - std::fabs(amplitudeDps_)) * k);
        hi = std::max(hi, (biasDps_ + std::fabs(amplitudeDps_)) * k);
    } else {
        d.fit->data()->clear();
        d.fit->removeFromLegend();
    }

    d.raw->setVisible(rawVisible_);
    if (rawVisible_) {
        QVector<QCPGraphData> rd;
        rd.reserve(static_cast<int>(d.rawPts.size()));
        for (const auto& pt : d.rawPts)
            rd.push_back(QCPGraphData(pt.first, pt.second * k));
        if (!(lo <= hi) && rd.size() >= 2) { // nothing else to scale to yet: the bulk of the raw samples
            std::vector<double> v;
            v.reserve(static_cast<std::size_t>(rd.size()));
            for (const auto& pt : rd)
                v.push_back(pt.value);
            const auto at = [&v](double q) {
                const auto i = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
                std::nth_element(v.begin(), v.begin() + i, v.end());
                return v[static_cast<std::size_t>(i)];
            };
            lo = at(0.02);
            hi = at(0.98);
        }
        d.raw->data()->set(rd, false);
        if (!d.rawPts.empty())
            d.raw->addToLegend();
    } else {
        d.raw->data()->clear();
        d.raw->removeFromLegend();
    }
    detail::orderLegend(customPlot(), {d.raw, d.means, d.fit, d.meansY, d.fitY});
    if (!(lo <= hi)) {
        lo = -15.0 * k / 3600.0;
        hi = 15.0 * k / 3600.0;
    }
    const double span = std::max(hi - lo, 1e-3 * k / 3600.0);
    d.main->axis(QCPAxis::atLeft)->setRange(lo - 0.08 * span, hi + 0.08 * span);
    const double rmax = std::max({std::fabs(rlo), std::fabs(rhi), 1e-3 * k / 3600.0});
    d.resid->axis(QCPAxis::atLeft)->setRange(-1.15 * rmax, 1.15 * rmax);
    requestReplot();
}

} // namespace northseek::widgets
