#pragma once
// The report's plots: each is something that paints itself into a rectangle of any QPainter, so the same
// drawing goes into the PDF (vectors), the HTML (inline SVG) and the exported PNG/SVG/PDF files.
#include "widgets/report/report.h"
#include "widgets/report/report_model.h"

#include <QByteArray>
#include <QString>

#include <functional>
#include <vector>

class QPainter;
class QRectF;

namespace northseek::report {

struct ReportPlot {
    QString id;           // file name stem: "rate_time", "rate_angle", "allan", "convergence"
    QString title;        // drawn above the plot
    QString caption;      // one sentence under it: what to look at
    double aspect = 0.55; // height / width
    std::function<void(QPainter* painter, const QRectF& rect)> paint; // the plot area, below the title
};

// The plots the model has data for, in report order.
std::vector<ReportPlot> buildPlots(const ReportModel& model);

// Title + plot into `rect` (the PDF's inline object, the SVG, the PNG all call this).
void paintPlot(const ReportPlot& plot, QPainter* painter, const QRectF& rect);

// The plot as a standalone SVG document (UTF-8), `width` x width*aspect user units.
QByteArray plotSvg(const ReportPlot& plot, int width);

// Writes the plot to `path` as PNG (2x for print), SVG or a one-page vector PDF.
bool exportPlot(const ReportPlot& plot, const QString& path, PlotFormat format, QString* error);

} // namespace northseek::report
