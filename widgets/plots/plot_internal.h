#pragma once
// Shared styling helpers of the plot implementations. Includes qcustomplot.h: include from widgets/ .cpp
// only.
#include "widgets/plots/plot_widget.h"

#include <qcustomplot.h>

#include <vector>

namespace northseek::widgets::detail {

void styleAxis(QCPAxis* axis, const PlotColors& c, const QFont& font);
void styleAxisRect(QCPAxisRect* rect, const PlotColors& c, const QFont& font);
void styleLegend(QCPLegend* legend, const PlotColors& c, const QFont& font);
QPen pen(const QColor& colour, double width, Qt::PenStyle style = Qt::SolidLine);
// Copies the vectors into the graph (keys sorted) in one go.
void setGraphData(QCPGraph* graph, const std::vector<double>& keys, const std::vector<double>& values);

} // namespace northseek::widgets::detail
