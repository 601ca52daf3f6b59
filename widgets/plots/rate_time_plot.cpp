#include "widgets/plots/rate_time_plot.h"
#include "widgets/plots/minmax_pyramid.h"
#include "widgets/plots/plot_internal.h"

#include <QFontMetrics>

#include <algorithm>
#include <cmath>
#include <limits>

namespace northseek::widgets {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
enum Channel { Raw = 0, Filtered = 1, Angle = 2, Temp = 3 };
// The IMU pyramid's channels: the y and z gyros, raw and filtered, and z outside the moves. The table turns
// about z, so z reads the table's rate while it moves (tens of deg/s against the Earth's 15 deg/h): the rate
// axis is ranged on z outside the moves, and a move's z runs off the plot rather than flattening the rest.
enum AxisChannel { RawY = 0, RawZ = 1, FilteredY = 2, FilteredZ = 3, RawZStill = 4, AxisChannels = 5 };

struct PhaseSpan {
    double t0, t1;
    Phase phase;
};

// Shades the phase spans behind the grid. A layerable (not one item per span) so thousands of dwells cost one
// binary search and only the visible rectangles.
class PhaseLayer : public QCPLayerable {
public:
    PhaseLayer(QCustomPlot* plot, QCPAxisRect* rect, const std::vector<PhaseSpan>* spans)
        : QCPLayerable(plot, QStringLiteral("background")), rect_(rect), spans_(spans) {}
    QColor colour[4];

protected:
    void applyDefaultAntialiasingHint(QCPPainter* painter) const override { painter->setAntialiasing(false); }
    QRect clipRect() const override { return rect_->rect(); }
    void draw(QCPPainter* painter) override {
        const QCPAxis* x = rect_->axis(QCPAxis::atBottom);
        const QCPRange r = x->range();
        auto it = std::lower_bound(spans_->begin(), spans_->end(), r.lower,
                                   [](const PhaseSpan& s, double t) { return s.t1 < t; });
        const QRect box = rect_->rect();
        painter->setPen(Qt::NoPen);
        for (; it != spans_->end() && it->t0 <= r.upper; ++it) {
            const QColor& c = colour[static_cast<int>(it->phase)];
            if (c.alpha() == 0)
                continue;
            const double px0 = x->coordToPixel(it->t0), px1 = x->coordToPixel(it->t1);
            painter->setBrush(c);
            painter->drawRect(QRectF(QPointF(std::min(px0, px1), box.top()),
                                     QPointF(std::max(px0, px1) + 0.5, box.bottom() + 1)));
        }
    }

private:
    QCPAxisRect* rect_;
    const std::vector<PhaseSpan>* spans_;
};

void yRangeOf(const std::vector<double>& v, double& lo, double& hi) {
    for (double x : v)
        if (std::isfinite(x)) {
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
}

// The 1 % and 99 % points of the drawn values: the filter restarts at every move and its first outputs swing
// far past the dwell's level, a few pixel columns that would otherwise set the axis and flatten the signal.
void robustRangeOf(std::vector<double> v, double& lo, double& hi) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    if (v.empty())
        return;
    const auto at = [&v](double q) {
        auto it = v.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
        std::nth_element(v.begin(), it, v.end());
        return *it;
    };
    lo = at(0.01);
    hi = at(0.99);
}

QCPRange padded(double lo, double hi, double minHalfSpan) {
    if (!(lo <= hi))
        return {-minHalfSpan, minHalfSpan};
    double span = hi - lo;
    if (span < 2 * minHalfSpan) {
        const double mid = 0.5 * (lo + hi);
        return {mid - minHalfSpan, mid + minHalfSpan};
    }
    return {lo - 0.06 * span, hi + 0.06 * span};
}
} // namespace

struct RateTimePlot::Impl {
    MinMaxPyramid data{4};
    std::unique_ptr<MinMaxPyramid> axes; // y and z gyros: only once a sample has one
    bool hasY = false, hasZ = false, hasFilteredY = false, hasFilteredZ = false;
    QCPGraph *rawY = nullptr, *rawZ = nullptr, *filteredY = nullptr, *filteredZ = nullptr;
    std::vector<PhaseSpan> spans;
    bool hasFiltered = false, hasAngle = false, hasTemp = false, phaseSeen[4] = {false, false, false, false};
    bool showRaw = true, showFiltered = true, showAngle = true, showPhases = true;
    QCPGraph *raw = nullptr, *filtered = nullptr, *angle = nullptr, *temp = nullptr;
    QCPGraph* phaseLegend[4] = {nullptr, nullptr, nullptr, nullptr};
    // The filtered rate and the temperature get their own strip under the raw rate (issue 19 item 8): the raw
    // noise (+-1000 deg/h on a MEMS part) would set a shared axis and flatten the ~13 deg/h signal the filter
    // carries. The strip follows the main time axis.
    QCPAxisRect* strip = nullptr;
    PhaseLayer *phases = nullptr, *stripPhases = nullptr;
    std::vector<double> keys, values;
    // Full y-axis titles (as translated) and their unit-only short forms, for axis rects too short to hold
    // them.
    QString titles[4], shortTitles[4];
};

namespace {
// A vertical title longer than its axis rect is tall runs into the rect above or below it (1024x600 screens):
// then the title is only its unit.
void fitTitle(QCPAxis* axis, const QString& full, const QString& shortForm) {
    const int room = axis->axisRect()->rect().height();
    const bool fits = room <= 0 || QFontMetrics(axis->labelFont()).horizontalAdvance(full) <= room;
    axis->setLabel(fits ? full : shortForm);
}
} // namespace

RateTimePlot::RateTimePlot(QWidget* parent) : PlotWidget(parent), d_(std::make_unique<Impl>()) {
    QCustomPlot* p = customPlot();
    QCPAxisRect* rect = p->axisRect();
    d_->phases = new PhaseLayer(p, rect, &d_->spans);
    d_->strip = new QCPAxisRect(p);
    d_->stripPhases = new PhaseLayer(p, d_->strip, &d_->spans);
    QCPAxis* stripX = d_->strip->axis(QCPAxis::atBottom);
    QCPAxis* stripY = d_->strip->axis(QCPAxis::atLeft);
    QCPAxis* stripT = d_->strip->axis(QCPAxis::atRight);
    // Drawn in creation order: a three-axis IMU's z, then y, under x (the single-axis trace every run has and
    // the one the filtered strip and the heading start from), each in its own colour.
    d_->rawZ = p->addGraph(p->xAxis, p->yAxis);
    d_->rawY = p->addGraph(p->xAxis, p->yAxis);
    d_->raw = p->addGraph(p->xAxis, p->yAxis);
    d_->filteredZ = p->addGraph(stripX, stripY);
    d_->filteredY = p->addGraph(stripX, stripY);
    d_->filtered = p->addGraph(stripX, stripY);
    d_->angle = p->addGraph(p->xAxis, p->yAxis2);
    d_->temp = p->addGraph(stripX, stripT);
    for (QCPGraph* g : {d_->rawY, d_->rawZ, d_->filteredY, d_->filteredZ}) {
        g->setAdaptiveSampling(false);
        g->removeFromLegend();
    }
    for (int ph = 1; ph < 4; ++ph) {
        d_->phaseLegend[ph] = p->addGraph(p->xAxis, p->yAxis);
        d_->phaseLegend[ph]->removeFromLegend();
    }
    d_->raw->setAdaptiveSampling(false); // already decimated: at most two points per column
    d_->filtered->setAdaptiveSampling(false);
    d_->angle->setAdaptiveSampling(false);
    d_->temp->setAdaptiveSampling(false);
    p->yAxis2->setVisible(true);
    p->yAxis2->setTickLabels(true);
    QSharedPointer<QCPAxisTickerTime> ticker(new QCPAxisTickerTime);
    ticker->setTimeFormat(QStringLiteral("%h:%m:%s"));
    p->xAxis->setTicker(ticker);
    QSharedPointer<QCPAxisTickerFixed> angleTicker(new QCPAxisTickerFixed);
    angleTicker->setTickStep(90.0);
    angleTicker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    p->yAxis2->setTicker(angleTicker);

    detail::placeLegendAbove(p, 0, QMargins(4, 2, 4, 2));
    p->plotLayout()->addElement(2, 0, d_->strip);
    p->plotLayout()->setRowStretchFactor(1, 1.0);
    p->plotLayout()->setRowStretchFactor(2, 0.55);
    auto* margins = new QCPMarginGroup(p);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    d_->strip->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    stripX->setTicker(ticker);
    stripT->setVisible(false);
    connect(p->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), stripX,
            qOverload<const QCPRange&>(&QCPAxis::setRange));

    p->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    rect->setRangeDrag(Qt::Horizontal);
    rect->setRangeZoom(Qt::Horizontal);
    rect->setRangeDragAxes(p->xAxis, p->yAxis);
    rect->setRangeZoomAxes(p->xAxis, p->yAxis);
    connect(p, &QCustomPlot::mouseWheel, this, [this] { following_ = false; });
    connect(p, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        if (e->buttons() & Qt::LeftButton)
            following_ = false;
    });
    connect(p, &QCustomPlot::mouseDoubleClick, this, [this] { showAll(); });
    connect(p->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this] { requestReplot(); });
    retranslate();
    restyle();
}

RateTimePlot::~RateTimePlot() = default;

void RateTimePlot::retranslate() {
    QCustomPlot* p = customPlot();
    const QString unit = unit_ == RateUnit::DegPerHour ? tr("°/h") : tr("°/s");
    p->xAxis->setLabel(tr("Gyro time (h:mm:ss)"));
    d_->titles[0] = tr("Rate (%1)").arg(unit);
    d_->titles[1] = tr("Table angle (°)");
    d_->titles[2] = tr("Filtered (%1)").arg(unit);
    d_->titles[3] = tr("Temperature (°C)");
    d_->shortTitles[0] = d_->shortTitles[2] = unit;
    d_->shortTitles[1] = QStringLiteral("°");
    d_->shortTitles[3] = QStringLiteral("°C");
    p->yAxis->setLabel(d_->titles[0]);
    p->yAxis2->setLabel(d_->titles[1]);
    d_->strip->axis(QCPAxis::atLeft)->setLabel(d_->titles[2]);
    d_->strip->axis(QCPAxis::atRight)->setLabel(d_->titles[3]);
    d_->temp->setName(tr("Temperature"));
    // With more than one gyro axis the legend names the axes (with their unit: it is read without the axis
    // titles), one entry each, for its raw and its filtered trace alike (prepareData).
    const bool imu = d_->hasY || d_->hasZ;
    const QString axisNames[3] = {tr("x gyro (%1)").arg(unit), tr("y gyro (%1)").arg(unit),
                                  tr("z gyro (%1)").arg(unit)};
    d_->raw->setName(imu ? axisNames[0] : tr("Raw rate"));
    d_->filtered->setName(imu ? axisNames[0] : tr("Filtered rate"));
    d_->rawY->setName(axisNames[1]);
    d_->filteredY->setName(axisNames[1]);
    d_->rawZ->setName(axisNames[2]);
    d_->filteredZ->setName(axisNames[2]);
    d_->angle->setName(tr("Table angle"));
    d_->phaseLegend[static_cast<int>(Phase::Move)]->setName(tr("Moving"));
    d_->phaseLegend[static_cast<int>(Phase::Settle)]->setName(tr("Settling"));
    d_->phaseLegend[static_cast<int>(Phase::Dwell)]->setName(tr("Dwell"));
}

void RateTimePlot::applyColors(const PlotColors& c) {
    QCustomPlot* p = customPlot();
    detail::styleAxisRect(p->axisRect(), c, font());
    detail::styleAxisRect(d_->strip, c, font());
    d_->temp->setPen(detail::pen(c.foreground, 1.0, Qt::DotLine));
    detail::styleLegend(p->legend, c, font());
    // Three noise bands over each other: x lets the y and z under it show through.
    QColor rawX = c.raw;
    if (d_->hasY || d_->hasZ)
        rawX.setAlpha(170);
    d_->raw->setPen(detail::pen(rawX, 1.0));
    d_->filtered->setPen(detail::pen(c.filtered, 2.0));
    d_->angle->setPen(detail::pen(c.angle, 1.5, Qt::DashLine));
    d_->rawY->setPen(detail::pen(c.rawY, 1.0));
    d_->rawZ->setPen(detail::pen(c.rawZ, 1.0));
    d_->filteredY->setPen(detail::pen(c.filteredY, 2.0));
    d_->filteredZ->setPen(detail::pen(c.filteredZ, 2.0));
    const QColor shade[4] = {QColor(0, 0, 0, 0), c.moveShade, c.settleShade, c.dwellShade};
    for (int ph = 0; ph < 4; ++ph)
        d_->phases->colour[ph] = d_->stripPhases->colour[ph] = shade[ph];
    for (int ph = 1; ph < 4; ++ph) {
        QColor solid = shade[ph];
        solid.setAlpha(std::min(255, shade[ph].alpha() * 3));
        d_->phaseLegend[ph]->setPen(detail::pen(solid, 8.0));
    }
}

void RateTimePlot::appendSamples(const std::vector<Sample>& samples, const std::vector<double>& filteredDps) {
    appendSamples(samples.data(), samples.size(),
                  filteredDps.size() == samples.size() && !filteredDps.empty() ? filteredDps.data()
                                                                               : nullptr);
}

void RateTimePlot::appendSamples(const Sample* s, std::size_t n, const double* filteredDps,
                                 const double* filteredYDps, const double* filteredZDps) {
    if (n == 0)
        return;
    Impl& d = *d_;
    const bool wasImu = d.hasY || d.hasZ;
    for (std::size_t i = 0; i < n; ++i) {
        if (!d.axes && !std::isfinite(s[i].rate_y_dps) && !std::isfinite(s[i].rate_z_dps))
            continue;
        if (!d.axes)
            d.axes = std::make_unique<MinMaxPyramid>(AxisChannels);
        const double v[AxisChannels] = {
            s[i].rate_y_dps, s[i].rate_z_dps, filteredYDps ? filteredYDps[i] : kNaN,
            filteredZDps ? filteredZDps[i] : kNaN, s[i].phase == Phase::Move ? kNaN : s[i].rate_z_dps};
        if (!std::isfinite(s[i].t_s) || !d.axes->append(s[i].t_s, v))
            continue;
        d.hasY = d.hasY || std::isfinite(v[RawY]);
        d.hasZ = d.hasZ || std::isfinite(v[RawZ]);
        d.hasFilteredY = d.hasFilteredY || std::isfinite(v[FilteredY]);
        d.hasFilteredZ = d.hasFilteredZ || std::isfinite(v[FilteredZ]);
    }
    if (!wasImu && (d.hasY || d.hasZ)) {
        retranslate(); // the x trace's name now says its axis
        restyle();
    }
    d.data.reserve(d.data.size() + n);
    for (std::size_t i = 0; i < n; ++i) {
        const double v[4] = {s[i].rate_dps, filteredDps ? filteredDps[i] : kNaN, s[i].table_deg, s[i].temp_c};
        if (!std::isfinite(s[i].t_s) || !d.data.append(s[i].t_s, v))
            continue;
        d.hasFiltered = d.hasFiltered || std::isfinite(v[1]);
        d.hasAngle = d.hasAngle || std::isfinite(v[2]);
        d.hasTemp = d.hasTemp || std::isfinite(v[3]);
        const Phase ph = s[i].phase;
        if (!d.spans.empty())
            d.spans.back().t1 = s[i].t_s;
        if (d.spans.empty() || d.spans.back().phase != ph)
            d.spans.push_back({s[i].t_s, s[i].t_s, ph});
        if (!d.phaseSeen[static_cast<int>(ph)] && ph != Phase::Unknown) {
            d.phaseSeen[static_cast<int>(ph)] = true;
            if (d.showPhases)
                d.phaseLegend[static_cast<int>(ph)]->addToLegend();
        }
    }
    requestReplot();
}

void RateTimePlot::clear() {
    d_->data.clear();
    d_->spans.clear();
    d_->hasFiltered = d_->hasAngle = d_->hasTemp = false;
    d_->axes.reset();
    d_->hasY = d_->hasZ = d_->hasFilteredY = d_->hasFilteredZ = false;
    retranslate();
    restyle();
    for (int ph = 0; ph < 4; ++ph) {
        d_->phaseSeen[ph] = false;
        if (d_->phaseLegend[ph])
            d_->phaseLegend[ph]->removeFromLegend();
    }
    following_ = true;
    requestReplot();
}

void RateTimePlot::setRateUnit(RateUnit unit) {
    unit_ = unit;
    retranslate();
    requestReplot();
}

void RateTimePlot::setRawVisible(bool visible) {
    d_->showRaw = visible;
    requestReplot();
}
void RateTimePlot::setFilteredVisible(bool visible) {
    d_->showFiltered = visible;
    requestReplot();
}
void RateTimePlot::setTableAngleVisible(bool visible) {
    d_->showAngle = visible;
    requestReplot();
}
void RateTimePlot::setPhasesVisible(bool visible) {
    d_->showPhases = visible;
    d_->phases->setVisible(visible);
    d_->stripPhases->setVisible(visible);
    for (int ph = 1; ph < 4; ++ph) {
        if (visible && d_->phaseSeen[ph])
            d_->phaseLegend[ph]->addToLegend();
        else
            d_->phaseLegend[ph]->removeFromLegend();
    }
    requestReplot();
}

void RateTimePlot::showAll() {
    following_ = true;
    requestReplot();
}

void RateTimePlot::setVisibleTimeRange(double t0S, double t1S) {
    if (!(t1S > t0S))
        return;
    following_ = false;
    customPlot()->xAxis->setRange(t0S, t1S);
    requestReplot();
}

std::size_t RateTimePlot::sampleCount() const {
    return d_->data.size();
}
double RateTimePlot::firstTimeS() const {
    return d_->data.firstTime();
}
double RateTimePlot::lastTimeS() const {
    return d_->data.lastTime();
}

void RateTimePlot::timeRange(double& lo, double& hi) const {
    lo = customPlot()->xAxis->range().lower;
    hi = customPlot()->xAxis->range().upper;
}
void RateTimePlot::rateRange(double& lo, double& hi) const {
    lo = customPlot()->yAxis->range().lower;
    hi = customPlot()->yAxis->range().upper;
}
void RateTimePlot::filteredRange(double& lo, double& hi) const {
    lo = d_->strip->axis(QCPAxis::atLeft)->range().lower;
    hi = d_->strip->axis(QCPAxis::atLeft)->range().upper;
}
bool RateTimePlot::temperatureShown() const {
    return d_->temp->visible();
}
int RateTimePlot::axisCount() const {
    return d_->hasZ ? 3 : d_->hasY ? 2 : 1;
}
std::size_t RateTimePlot::drawnAxisPoints(int axis, bool filtered) const {
    const QCPGraph* const graphs[3][2] = {
        {d_->raw, d_->filtered}, {d_->rawY, d_->filteredY}, {d_->rawZ, d_->filteredZ}};
    if (axis < 0 || axis > 2)
        return 0;
    const QCPGraph* g = graphs[axis][filtered ? 1 : 0];
    return g->visible() ? static_cast<std::size_t>(g->dataCount()) : 0;
}

void RateTimePlot::prepareData(int widthPx) {
    Impl& d = *d_;
    QCustomPlot* p = customPlot();
    if (following_ && !d.data.empty()) {
        const double t0 = d.data.firstTime(), t1 = d.data.lastTime();
        const QSignalBlocker block(p->xAxis);
        p->xAxis->setRange(t0, t1 > t0 ? t1 : t0 + 1.0);
    }
    const QCPRange r = p->xAxis->range();
    d.strip->axis(QCPAxis::atBottom)->setRange(r); // the follow above set the range with signals blocked
    const double scale = unit_ == RateUnit::DegPerHour ? 3600.0 : 1.0;
    const int columns = std::max(10, widthPx);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    drawnPoints_ = 0;
    auto fillFrom = [&](const MinMaxPyramid& from, QCPGraph* g, int channel, bool show, double factor,
                        bool ranged) {
        g->setVisible(show);
        if (!show) {
            g->data()->clear();
            return;
        }
        from.decimate(channel, r.lower, r.upper, columns, d.keys, d.values);
        if (factor != 1.0)
            for (double& v : d.values)
                v *= factor;
        if (ranged)
            yRangeOf(d.values, lo, hi);
        detail::setGraphData(g, d.keys, d.values);
        drawnPoints_ += d.keys.size();
    };
    auto fill = [&](QCPGraph* g, int channel, bool show, double factor, bool ranged) {
        fillFrom(d.data, g, channel, show, factor, ranged);
    };
    const auto legend = [](QCPGraph* g, bool shown) {
        if (shown)
            g->addToLegend();
        else
            g->removeFromLegend();
    };
    // The IMU's y and z gyros share the rate axis with x (the same units, the Earth rate's sinusoid on x and
    // y and a constant -omega sin(lat) on z), so all of them set its range.
    static const MinMaxPyramid empty(AxisChannels); // a stream without the IMU axes draws none of them
    const MinMaxPyramid& axes = d.axes ? *d.axes : empty;
    fill(d.raw, Raw, d.showRaw, scale, true);
    fillFrom(axes, d.rawY, RawY, d.showRaw && d.hasY, scale, true);
    fillFrom(axes, d.rawZ, RawZ, d.showRaw && d.hasZ, scale, false);
    if (d.rawZ->visible()) {
        axes.decimate(RawZStill, r.lower, r.upper, columns, d.keys, d.values);
        for (double& v : d.values)
            v *= scale;
        yRangeOf(d.values, lo, hi);
    }
    const double rlo = lo, rhi = hi;
    lo = std::numeric_limits<double>::infinity(), hi = -lo;
    fill(d.filtered, Filtered, d.showFiltered && d.hasFiltered, scale, false);
    double flo = lo, fhi = hi;
    std::vector<double> filteredValues = d.filtered->visible() ? d.values : std::vector<double>{};
    fillFrom(axes, d.filteredY, FilteredY, d.showFiltered && d.hasFilteredY, scale, false);
    if (d.filteredY->visible())
        filteredValues.insert(filteredValues.end(), d.values.begin(), d.values.end());
    fillFrom(axes, d.filteredZ, FilteredZ, d.showFiltered && d.hasFilteredZ, scale, false);
    if (d.filteredZ->visible())
        filteredValues.insert(filteredValues.end(), d.values.begin(), d.values.end());
    robustRangeOf(std::move(filteredValues), flo, fhi);
    lo = rlo, hi = rhi;
    // A three-axis IMU: one entry per axis, so the legend still fits a 1024x600 screen: the axis' filtered
    // trace (bold, in the axis' hue, of which its raw trace is a light tint), or its raw one when the
    // filter is hidden.
    const bool imu = d.hasY || d.hasZ;
    legend(d.raw, !imu || !d.filtered->visible());
    legend(d.rawY, d.rawY->visible() && !d.filteredY->visible());
    legend(d.rawZ, d.rawZ->visible() && !d.filteredZ->visible());
    legend(d.filtered, d.filtered->visible());
    legend(d.filteredY, d.filteredY->visible());
    legend(d.filteredZ, d.filteredZ->visible());
    double alo = std::numeric_limits<double>::infinity(), ahi = -alo;
    const bool angle = d.showAngle && d.hasAngle;
    fill(d.angle, Angle, angle, 1.0, false);
    if (angle) {
        yRangeOf(d.values, alo, ahi);
        d.angle->addToLegend();
    } else {
        d.angle->removeFromLegend();
    }
    double tlo = std::numeric_limits<double>::infinity(), thi = -tlo;
    fill(d.temp, Temp, d.hasTemp, 1.0, false);
    if (d.hasTemp) {
        yRangeOf(d.values, tlo, thi);
        d.temp->addToLegend();
    } else {
        d.temp->removeFromLegend();
    }
    p->yAxis2->setVisible(angle);
    p->yAxis->setRange(padded(lo, hi, scale * 1e-4));
    p->yAxis2->setRange(padded(alo, ahi, 5.0));
    d.strip->axis(QCPAxis::atLeft)->setRange(padded(flo, fhi, scale * 1e-5));
    d.strip->axis(QCPAxis::atRight)->setVisible(d.hasTemp);
    d.strip->axis(QCPAxis::atRight)->setRange(padded(tlo, thi, 0.5));
    detail::orderLegend(p, {d.raw, d.filtered, d.rawY, d.filteredY, d.rawZ, d.filteredZ, d.angle, d.temp,
                            d.phaseLegend[1], d.phaseLegend[2], d.phaseLegend[3]});
    QCPAxis* const yAxes[4] = {p->yAxis, p->yAxis2, d.strip->axis(QCPAxis::atLeft),
                               d.strip->axis(QCPAxis::atRight)};
    for (int i = 0; i < 4; ++i)
        fitTitle(yAxes[i], d.titles[i], d.shortTitles[i]);
}

} // namespace northseek::widgets
