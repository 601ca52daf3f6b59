#pragma once
// Report export (issue #9): a finished or replayed session folder (session.json + samples.csv + events.csv)
// becomes a report that stands on its own, as PDF (A4 or Letter, page numbers, session id in the footer,
// plots as vectors, no plot split across pages) and self-contained HTML (plots as inline SVG), plus the
// per-position table and result as CSV, the whole result as JSON (the `analyze` JSON) and each plot as
// PNG/SVG/PDF. The GUI's File > Export report and `northseek-cli report` both call writeReport().
#include <QString>

#include <functional>

namespace northseek::report {

enum class PageSize { A4, Letter };
enum class PlotFormat { Png, Svg, Pdf };

struct ReportOptions {
    QString pdfPath;  // empty: no PDF
    QString htmlPath; // empty: no HTML
    QString csvPath;  // per-position table + result
    QString jsonPath; // the analyze JSON of every method
    QString plotsDir; // one file per plot (created if missing)
    PlotFormat plotFormat = PlotFormat::Svg;
    PageSize pageSize = PageSize::A4;
    QString title; // empty: "North-finding report" or "Noise characterization" for a static session
    // Called with a fraction in [0, 1] and what is being done ("reading samples", "Allan deviation", ...).
    std::function<void(double fraction, const QString& stage)> progress;
};

// Writes every output named in `options`. Returns false with a one-line `*error` a user can act on
// ("no session.json in /path (not a session folder?)", "cannot write /x/r.pdf: Permission denied").
// Needs a QGuiApplication (the CLI makes one on the offscreen platform). Outputs are written atomically.
bool writeReport(const QString& sessionDir, const ReportOptions& options, QString* error);

QString pageSizeName(PageSize size);                     // "a4" | "letter"
bool parsePageSize(const QString& name, PageSize* size); // case-insensitive
QString plotFormatName(PlotFormat format);               // "png" | "svg" | "pdf"
bool parsePlotFormat(const QString& name, PlotFormat* format);

} // namespace northseek::report
