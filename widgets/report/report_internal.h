#pragma once
// What writeReport() (report.cpp) calls inside widgets/report; report.h is the public API. The PDF and the
// HTML are one document: buildHtml() for the browser, and for QTextDocument laid out on pages by renderPdf().
#include "widgets/report/report.h"
#include "widgets/report/report_model.h"
#include "widgets/report/report_plots.h"

#include <QByteArray>
#include <QString>

#include <cstddef>
#include <vector>

namespace northseek::report {

// Web: for browsers, plots as inline SVG. Print: for renderPdf(), a placeholder paragraph per plot.
enum class Target { Print, Web };

// The paragraph buildHtml() writes for plot `index` on paper; renderPdf() finds it and puts the plot there.
inline QString plotPlaceholder(size_t index) {
    return QStringLiteral("@@NSPLOT%1@@").arg(index);
}

// The whole report as one HTML document (report_html.cpp).
QString buildHtml(const ReportModel& m, const std::vector<ReportPlot>& plots, Target target);

// The paged PDF (report_pdf.cpp): `size` pages, page numbers and session id in the footer, plots as vectors.
bool renderPdf(const ReportModel& m, const std::vector<ReportPlot>& plots, PageSize size, QByteArray* pdf,
               QString* error);

// The data exports (report_exports.cpp): result + per-position table as CSV, every method as JSON, and one
// file per plot, named <id>.<format> in `dir`.
QByteArray buildCsv(const ReportModel& m);
QByteArray buildJson(const ReportModel& m);
bool exportPlots(const std::vector<ReportPlot>& plots, const QString& dir, PlotFormat format, QString* error);

} // namespace northseek::report
