#include "widgets/plots/prediction_plot.h"
#include "widgets/plots/plot_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace northseek::widgets {

struct PredictionPlot::Impl {
    QCPGraph *curve = nullptr, *target = nullptr, *end = nullptr;
    std::vector<double> t, s;
    double targetSigma = 0.0, endS = 0.0;
};

PredictionPlot::PredictionPlot(QWidget* parent) : PlotWidget(parent), d_(std::make_unique<Impl>()) {
    QCustomPlot* p = customPlot();
    QSharedPointer<QCPAxisTickerTime> ticker(new QCPAxisTickerTime);
    ticker->setTimeFormat(QStringLiteral("%h:%m"));
    ticker->setTickCount(4);
    p->xAxis->setTicker(ticker);
    p->yAxis->setScaleType(QCPAxis::stLogarithmic);
    p->yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new detail::Ticker125));
    d_->target = p->addGraph();
    d_->end = p->addGraph();
    d_->curve = p->addGraph();
    detail::placeLegendAbove(p, 3, QMargins(3, 1, 3, 1));
    retranslate();
    restyle();
    rebuild();
}

PredictionPlot::~PredictionPlot() = default;

void PredictionPlot::retranslate() {
    customPlot()->xAxis->setLabel(tr("Total time (h:mm)"));
    customPlot()->yAxis->setLabel(tr("Predicted 1σ (°)"));
    d_->curve->setName(tr("Predicted σ"));
    d_->target->setName(tr("Target"));
    d_->end->setName(tr("Plan end"));
}

void PredictionPlot::applyColors(const PlotColors& c) {
    QCustomPlot* p = customPlot();
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() > 0 ? f.pointSizeF() * 0.92 : 8.0);
    detail::styleAxisRect(p->axisRect(), c, f);
    detail::styleLegend(p->legend, c, f);
    d_->curve->setPen(detail::pen(c.predicted, 2.0));
    d_->target->setPen(detail::pen(c.target, 1.5, Qt::DashDotLine));
    d_->end->setPen(detail::pen(c.foreground, 1.2, Qt::DashLine));
}

void PredictionPlot::setPrediction(const std::vector<double>& timeS, const std::vector<double>& sigmaDeg) {
    d_->t.clear();
    d_->s.clear();
    for (std::size_t i = 0; i < std::min(timeS.size(), sigmaDeg.size()); ++i)
        if (std::isfinite(timeS[i]) && sigmaDeg[i] > 0.0 && std::isfinite(sigmaDeg[i])) {
            d_->t.push_back(timeS[i]);
            d_->s.push_back(sigmaDeg[i]);
        }
    rebuild();
}

void PredictionPlot::setTarget(double sigmaDeg) {
    d_->targetSigma = std::isfinite(sigmaDeg) ? sigmaDeg : 0.0;
    rebuild();
}

void PredictionPlot::setPlanEnd(double timeS) {
    d_->endS = std::isfinite(timeS) ? timeS : 0.0;
    rebuild();
}

void PredictionPlot::clear() {
    d_->t.clear();
    d_->s.clear();
    rebuild();
}

int PredictionPlot::pointCount() const {
    return static_cast<int>(d_->t.size());
}

void PredictionPlot::rebuild() {
    Impl& d = *d_;
    QCustomPlot* p = customPlot();
    d.curve->setData(QVector<double>(d.t.begin(), d.t.end()), QVector<double>(d.s.begin(), d.s.end()), true);
    double t1 = d.t.empty() ? 3600.0 : d.t.back();
    t1 = std::max(t1, d.endS * 1.1);
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (std::size_t i = 0; i < d.s.size(); ++i)
        if (d.t[i] >= 0.03 * t1) {
            lo = std::min(lo, d.s[i]);
            hi = std::max(hi, d.s[i]);
        }
    if (d.targetSigma > 0.0) {
        d.target->setData(QVector<double>{0.0, t1}, QVector<double>{d.targetSigma, d.targetSigma}, true);
        d.target->addToLegend();
        lo = std::min(lo, d.targetSigma);
        hi = std::max(hi, d.targetSigma);
    } else {
        d.target->data()->clear();
        d.target->removeFromLegend();
    }
    if (!(lo > 0.0) || !(hi > 0.0)) {
        lo = 0.5;
        hi = 20.0;
    }
    hi = std::min(hi, 180.0);
    lo = std::min(lo, hi / 2.0);
    p->yAxis->setRange(lo / 1.4, hi * 1.4);
    if (d.endS > 0.0) {
        d.end->setData(QVector<double>{d.endS, d.endS}, QVector<double>{lo / 1.4, hi * 1.4}, true);
        d.end->addToLegend();
    } else {
        d.end->data()->clear();
        d.end->removeFromLegend();
    }
    p->xAxis->setRange(0.0, t1);
    requestReplot();
}

} // namespace northseek::widgets
