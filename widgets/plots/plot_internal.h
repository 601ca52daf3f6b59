#pragma once
// Shared styling helpers of the plot implementations. Includes qcustomplot.h: include from widgets/ .cpp
// only.
#include "widgets/plots/plot_widget.h"

#include <qcustomplot.h>

#include <initializer_list>
#include <vector>

namespace northseek::widgets::detail {

// Log axis ticks at 1, 2, 5 x 10^k (readable over one or two decades, where decade ticks alone are too few).
class Ticker125 : public QCPAxisTicker {
protected:
    QVector<double> createTickVector(double tickStep, const QCPRange& range) override;
    int getSubTickCount(double) override { return 0; }
    QString getTickLabel(double tick, const QLocale& locale, QChar formatChar, int precision) override;
};

// Linear ticks labelled modulo 360 (an unwrapped heading axis still reads 0..360).
class TickerWrap360 : public QCPAxisTicker {
protected:
    QString getTickLabel(double tick, const QLocale& locale, QChar formatChar, int precision) override;
};

void styleAxis(QCPAxis* axis, const PlotColors& c, const QFont& font);
void styleAxisRect(QCPAxisRect* rect, const PlotColors& c, const QFont& font);
void styleLegend(QCPLegend* legend, const PlotColors& c, const QFont& font);
// Puts the plot's legend in a row of its own above the axes (entries column-first, `wrap` per row; PlotWidget
// re-wraps them to the width before each replot), shown.
void placeLegendAbove(QCustomPlot* plot, int wrap, const QMargins& margins);
QPen pen(const QColor& colour, double width, Qt::PenStyle style = Qt::SolidLine);
// Copies the vectors into the graph (keys sorted) in one go.
void setGraphData(QCPGraph* graph, const std::vector<double>& keys, const std::vector<double>& values);
// Puts the legend entries of `order` that are in the legend into that order (one order whatever order the
// traces appeared in); nothing is rebuilt when they already are.
void orderLegend(QCustomPlot* plot, std::initializer_list<QCPAbstractPlottable*> order);

} // namespace northseek::widgets::detail
