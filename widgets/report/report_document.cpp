// One document builder (HTML) for both outputs: the web HTML gets the plots as inline SVG, the print HTML
// gets a placeholder per plot that becomes a QTextDocument inline object painting the plot with vectors, laid
// out on pages of the chosen size. A line never straddles a page in QTextDocumentLayout, and each plot is one
// line, so no plot is split across pages.
#include "widgets/report/report.h"
#include "widgets/report/report_model.h"
#include "widgets/report/report_plots.h"

#include "core/math/units.h"
#include "core/recording/estimate_json.h"
#include "core/version.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextObjectInterface>

#include <cmath>
#include <memory>

namespace northseek::report {

QString pageSizeName(PageSize size) {
    return size == PageSize::Letter ? QStringLiteral("letter") : QStringLiteral("a4");
}

bool parsePageSize(const QString& name, PageSize* size) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("a4"))
        *size = PageSize::A4;
    else if (n == QLatin1String("letter"))
        *size = PageSize::Letter;
    else
        return false;
    return true;
}

QString plotFormatName(PlotFormat format) {
    switch (format) {
    case PlotFormat::Png:
        return QStringLiteral("png");
    case PlotFormat::Pdf:
        return QStringLiteral("pdf");
    case PlotFormat::Svg:
        break;
    }
    return QStringLiteral("svg");
}

bool parsePlotFormat(const QString& name, PlotFormat* format) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("png"))
        *format = PlotFormat::Png;
    else if (n == QLatin1String("svg"))
        *format = PlotFormat::Svg;
    else if (n == QLatin1String("pdf"))
        *format = PlotFormat::Pdf;
    else
        return false;
    return true;
}

namespace {

enum class Target { Print, Web };

QString esc(const QString& s) {
    return s.toHtmlEscaped();
}

QString methodLabel(const std::string& method) {
    const QString m = QString::fromStdString(method);
    if (m == QLatin1String("fit"))
        return QStringLiteral("fit (N-position least squares)");
    if (m == QLatin1String("four-position"))
        return QStringLiteral("four-position (atan2)");
    if (m == QLatin1String("two-position"))
        return QStringLiteral("two-position (arccos, paper eq. 9)");
    if (m == QLatin1String("kalman"))
        return QStringLiteral("Kalman (state-space)");
    if (m == QLatin1String("continuous"))
        return QStringLiteral("continuous rotation");
    return m;
}

QString ciText(const HeadingEstimate& e) {
    if (!std::isfinite(e.ci95_low_deg) || !std::isfinite(e.ci95_high_deg))
        return QStringLiteral("–");
    return QStringLiteral("[%1, %2]").arg(formatHeading(e.ci95_low_deg), formatHeading(e.ci95_high_deg));
}

QString durationText(double s) {
    if (!std::isfinite(s) || s <= 0)
        return QStringLiteral("–");
    if (s < 120)
        return QStringLiteral("%1 s").arg(s, 0, 'f', 1);
    if (s < 7200)
        return QStringLiteral("%1 min").arg(s / 60.0, 0, 'f', 1);
    return QStringLiteral("%1 h").arg(s / 3600.0, 0, 'f', 2);
}

// Rates are shown in deg/h in tables (Earth rate is 15 deg/h); files keep deg/s, the contract unit.
QString dph(double dps, int decimals = 3) {
    if (!std::isfinite(dps))
        return QStringLiteral("–");
    return QString::number(units::degPerSToDegPerH(dps), 'f', decimals);
}

struct Html {
    QString s;
    Html& operator<<(const QString& t) {
        s += t;
        return *this;
    }
};

QString tableOpen(Target t) {
    // QTextDocument reads the attributes, browsers the CSS; both give a ruled table across the page.
    Q_UNUSED(t);
    return QStringLiteral(
        "<table class=\"grid\" width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\">");
}

QString row(const QStringList& cells, bool header = false) {
    const QString tag = header ? QStringLiteral("th") : QStringLiteral("td");
    QString r = QStringLiteral("<tr>");
    for (const QString& c : cells)
        r += QStringLiteral("<%1>%2</%1>").arg(tag, c);
    return r + QStringLiteral("</tr>");
}

QString kvRow(const QString& k, const QString& v) {
    return QStringLiteral("<tr><th align=\"left\" width=\"28%\">%1</th><td>%2</td></tr>").arg(k, v);
}

void resultBlock(const ReportModel& m, Html& h) {
    const MethodResult* r = m.primaryResult();
    h << QStringLiteral("<h2>Result</h2>");
    if (m.isStatic && !r) {
        const AllanSummary& a = m.allan;
        if (a.fitOk) {
            h << QStringLiteral(
                     "<p class=\"big\" style=\"font-size:18pt; font-weight:bold;\">ARW %1 ± %2 deg/√h"
                     "&#160;&#160; bias instability %3 ± %4 deg/h</p>")
                     .arg(formatNumber(a.model.arw_deg_per_sqrt_h, 3),
                          formatNumber(a.sigma.arw_deg_per_sqrt_h, 2),
                          formatNumber(a.model.bias_instability_deg_per_h, 3),
                          formatNumber(a.sigma.bias_instability_deg_per_h, 2));
            h << QStringLiteral(
                "<p>Static recording: this report is the noise characterization of the gyro "
                "(Allan deviation and IEEE Std 952 noise terms below). No heading is computed.</p>");
        } else {
            h << QStringLiteral(
                     "<p class=\"big\" style=\"font-size:16pt; font-weight:bold;\">No noise model: %1</p>")
                     .arg(esc(a.message.isEmpty() ? QStringLiteral("no samples") : a.message));
        }
        return;
    }
    if (!r) {
        h << QStringLiteral(
            "<p class=\"big\" style=\"font-size:16pt; font-weight:bold;\">No valid heading in this "
            "session.</p>");
        for (const MethodResult& mr : m.methods)
            if (!mr.estimate.error.empty())
                h << QStringLiteral("<p>%1: %2</p>")
                         .arg(esc(QString::fromStdString(mr.estimate.method)),
                              esc(QString::fromStdString(mr.estimate.error)));
        return;
    }
    const HeadingEstimate& e = r->estimate;
    h << QStringLiteral(
             "<table class=\"result\" width=\"100%\" cellspacing=\"0\" cellpadding=\"4\">"
             "<tr><td><span style=\"font-size:26pt; font-weight:bold;\">Heading %1°</span>"
             "<span style=\"font-size:20pt;\"> ± %2° (1σ)</span></td></tr>"
             "<tr><td><span style=\"font-size:14pt;\">95 % interval %3° &#160;·&#160; method: %4</span>"
             "</td></tr></table>")
             .arg(formatHeading(e.heading_deg), formatSigma(e.sigma_deg), ciText(e),
                  esc(methodLabel(e.method)));
    h << QStringLiteral(
        "<p>Heading: azimuth of the gyro's sensitive axis at table angle 0, clockwise from true "
        "north (METHOD.md §1). σ is the estimator's 1-sigma; the interval is the 95 % interval.</p>");
}

void methodsTable(const ReportModel& m, Html& h, Target t) {
    if (m.methods.empty())
        return;
    h << QStringLiteral("<h2>All methods on the same data</h2>") << tableOpen(t) << QStringLiteral("<thead>")
      << row({QStringLiteral("Method"), QStringLiteral("Heading (deg)"), QStringLiteral("σ (deg)"),
              QStringLiteral("95 % interval (deg)"), QStringLiteral("Amplitude (deg/h)"),
              QStringLiteral("Implied latitude (deg)"), QStringLiteral("Source")},
             true)
      << QStringLiteral("</thead><tbody>");
    for (size_t i = 0; i < m.methods.size(); ++i) {
        const MethodResult& mr = m.methods[i];
        const HeadingEstimate& e = mr.estimate;
        QString name = esc(QString::fromStdString(e.method));
        if (int(i) == m.primary)
            name = QStringLiteral("<b>%1</b>").arg(name);
        if (!e.valid) {
            h << QStringLiteral("<tr><td>%1</td><td colspan=\"5\">not available: %2</td><td>%3</td></tr>")
                     .arg(name, esc(QString::fromStdString(e.error)),
                          mr.recorded ? QStringLiteral("session.json") : QStringLiteral("recomputed"));
            continue;
        }
        h << row({name, formatHeading(e.heading_deg), formatSigma(e.sigma_deg), ciText(e),
                  dph(e.amplitude_dps), formatHeading(e.latitude_from_amplitude_deg),
                  mr.recorded ? QStringLiteral("session.json") : QStringLiteral("recomputed")});
    }
    h << QStringLiteral("</tbody></table>");
}

void setupTable(const ReportModel& m, Html& h, Target t) {
    h << QStringLiteral("<h2>Setup</h2>") << tableOpen(t);
    h << kvRow(QStringLiteral("Latitude"),
               std::isfinite(m.latitude_deg)
                   ? QStringLiteral("%1° %2")
                         .arg(std::abs(m.latitude_deg), 0, 'f', 4)
                         .arg(m.latitude_deg >= 0 ? QLatin1Char('N') : QLatin1Char('S'))
                   : QStringLiteral("not recorded"));
    if (m.devices.empty())
        h << kvRow(QStringLiteral("Devices"), QStringLiteral("not recorded"));
    for (const DeviceRow& d : m.devices) {
        QStringList parts;
        if (!d.model.isEmpty())
            parts << esc(d.model);
        if (!d.identity.isEmpty())
            parts << QStringLiteral("identity %1").arg(esc(d.identity));
        if (!d.protocol.isEmpty())
            parts << QStringLiteral("protocol %1").arg(esc(d.protocol));
        if (!d.port.isEmpty())
            parts << QStringLiteral("port %1").arg(esc(d.port));
        h << kvRow(d.role.isEmpty() ? QStringLiteral("Device")
                                    : esc(QString(d.role.left(1).toUpper() + d.role.mid(1))
                                              .replace(QLatin1Char('_'), QLatin1Char(' '))),
                   parts.join(QStringLiteral(", ")));
    }
    h << kvRow(QStringLiteral("Sensor"), m.sensor.isEmpty() ? QStringLiteral("not recorded") : esc(m.sensor));
    QString plan = esc(m.planName.isEmpty() ? QStringLiteral("not recorded") : m.planName);
    if (!m.planScheme.isEmpty())
        plan += QStringLiteral(" (%1)").arg(esc(m.planScheme));
    if (!m.planSummary.isEmpty())
        plan += QStringLiteral(": ") + esc(m.planSummary);
    h << kvRow(QStringLiteral("Plan"), plan);
    if (std::isfinite(m.trueHeading_deg) && !m.isStatic)
        h << kvRow(
            QStringLiteral("Simulated heading"),
            QStringLiteral("%1° (the truth of this simulated run)").arg(formatHeading(m.trueHeading_deg)));
    h << kvRow(QStringLiteral("Duration"), durationText(m.duration_s));
    h << kvRow(
        QStringLiteral("Sample rate"),
        m.tau0_s > 0
            ? QStringLiteral("%1 Hz (%2 samples)").arg(formatNumber(1.0 / m.tau0_s, 5)).arg(m.samples.size())
            : QStringLiteral("–"));
    h << kvRow(QStringLiteral("Start"), esc(m.startTime.isEmpty() ? QStringLiteral("–") : m.startTime));
    h << kvRow(QStringLiteral("End"), esc(m.endTime.isEmpty() ? QStringLiteral("–") : m.endTime));
    h << kvRow(QStringLiteral("Recorded with"),
               esc(m.softwareVersion.isEmpty() ? QStringLiteral("–") : m.softwareVersion));
    h << kvRow(QStringLiteral("Report made with"), esc(QString::fromStdString(versionLine("northseek"))));
    h << QStringLiteral("</table>");
}

void diagnostics(const ReportModel& m, Html& h) {
    const MethodResult* r = m.primaryResult();
    if (!r)
        return;
    const HeadingEstimate& e = r->estimate;
    h << QStringLiteral("<h2>Diagnostics</h2><ul>");
    if (std::isfinite(m.latitude_deg) && std::isfinite(e.amplitude_dps)) {
        // A = omega_e cos(phi) (METHOD.md section 2): the fitted amplitude checks latitude, scale factor,
        // leveling.
        const double expected = units::horizontalEarthRateDegPerS(m.latitude_deg);
        const double ratio = e.amplitude_dps / expected;
        QString sig;
        if (std::isfinite(e.amplitude_sigma_dps) && e.amplitude_sigma_dps > 0)
            sig = QStringLiteral(" ± %1").arg(dph(e.amplitude_sigma_dps));
        h << QStringLiteral("<li>Fitted amplitude %1%2 deg/h; expected Earth rate at %3° latitude "
                            "ω<sub>e</sub> cos φ = %4 deg/h (ratio %5).</li>")
                 .arg(dph(e.amplitude_dps), sig, QString::number(m.latitude_deg, 'f', 4), dph(expected),
                      QString::number(ratio, 'f', 3));
    }
    if (std::isfinite(e.latitude_from_amplitude_deg))
        h << QStringLiteral("<li>Latitude implied by the amplitude: %1° (recorded %2°).</li>")
                 .arg(formatHeading(e.latitude_from_amplitude_deg), QString::number(m.latitude_deg, 'f', 4));
    else if (std::isfinite(e.amplitude_dps))
        h << QStringLiteral(
            "<li>The amplitude exceeds the Earth rate: no latitude is implied (check the scale "
            "factor).</li>");
    if (std::isfinite(m.trueHeading_deg) && e.valid) {
        const double err = std::remainder(e.heading_deg - m.trueHeading_deg, 360.0);
        h << QStringLiteral("<li>Simulated run: the heading error is %1° = %2 σ.</li>")
                 .arg(QString::number(err, 'f', 2), QString::number(err / e.sigma_deg, 'f', 2));
    }
    if (std::isfinite(e.bias_dps))
        h << QStringLiteral("<li>Fitted bias %1 deg/h.</li>").arg(dph(e.bias_dps));
    for (const std::string& d : e.diagnostics)
        h << QStringLiteral("<li>%1</li>").arg(esc(QString::fromStdString(d)));
    h << QStringLiteral("</ul>");
}

void positionsTable(const ReportModel& m, Html& h, Target t) {
    const MethodResult* r = m.primaryResult();
    if (!r || r->estimate.positions.empty())
        return;
    h << QStringLiteral("<h2>Per-position means (%1)</h2>")
             .arg(esc(QString::fromStdString(r->estimate.method)))
      << tableOpen(t) << QStringLiteral("<thead>")
      << row({QStringLiteral("#"), QStringLiteral("Table angle (deg)"), QStringLiteral("Mean rate (deg/h)"),
              QStringLiteral("Std. error (deg/h)"), QStringLiteral("Samples"),
              QStringLiteral("Residual (deg/h)")},
             true)
      << QStringLiteral("</thead><tbody>");
    int k = 0;
    for (const PositionMean& p : r->estimate.positions)
        h << row({QString::number(k++), QString::number(p.table_deg, 'f', 2), dph(p.mean_rate_dps),
                  dph(p.sem_dps), QString::number(p.samples), dph(p.residual_dps)});
    h << QStringLiteral("</tbody></table>");
}

void allanTable(const ReportModel& m, Html& h, Target t) {
    const AllanSummary& a = m.allan;
    h << QStringLiteral("<h2>Allan noise terms</h2>");
    if (!a.fitOk) {
        h << QStringLiteral("<p>No Allan noise model: %1</p>")
                 .arg(esc(a.message.isEmpty() ? QStringLiteral("no samples") : a.message));
        return;
    }
    auto term = [&](const QString& name, const QString& sym, double v, double s, const QString& unit) {
        h << row({name, sym, formatNumber(v, 4), formatNumber(s, 2), unit});
    };
    h << tableOpen(t) << QStringLiteral("<thead>")
      << row({QStringLiteral("Term (IEEE Std 952)"), QStringLiteral("Symbol"), QStringLiteral("Value"),
              QStringLiteral("1σ"), QStringLiteral("Unit")},
             true)
      << QStringLiteral("</thead><tbody>");
    term(QStringLiteral("Quantization"), QStringLiteral("Q"), a.model.quantization_deg,
         a.sigma.quantization_deg, QStringLiteral("deg"));
    term(QStringLiteral("Angle random walk"), QStringLiteral("N"), a.model.arw_deg_per_sqrt_h,
         a.sigma.arw_deg_per_sqrt_h, QStringLiteral("deg/√h"));
    term(QStringLiteral("Bias instability"), QStringLiteral("B"), a.model.bias_instability_deg_per_h,
         a.sigma.bias_instability_deg_per_h, QStringLiteral("deg/h"));
    term(QStringLiteral("Rate random walk"), QStringLiteral("K"), a.model.rrw_deg_per_h_per_sqrt_h,
         a.sigma.rrw_deg_per_h_per_sqrt_h, QStringLiteral("deg/h/√h"));
    term(QStringLiteral("Rate ramp"), QStringLiteral("R"), a.model.rate_ramp_deg_per_h2,
         a.sigma.rate_ramp_deg_per_h2, QStringLiteral("deg/h²"));
    h << QStringLiteral("</tbody></table>");
    h << QStringLiteral(
             "<p>Whole-curve weighted fit of AVAR(τ) = Σ C<sub>n</sub> τ<sup>n</sup> to the %1 curve "
             "(%2 samples); χ²/dof = %3.%4</p>")
             .arg(a.deviation.toUpper())
             .arg(qlonglong(a.samplesUsed))
             .arg(formatNumber(a.chi2PerDof, 3))
             .arg(a.message.isEmpty() ? QString() : QStringLiteral(" ") + esc(a.message));
}

void eventsSection(const ReportModel& m, Html& h, Target t) {
    h << QStringLiteral("<h2>Faults and recoveries</h2>");
    std::vector<const EventRow*> rows;
    for (const EventRow& e : m.events)
        if (e.fault || e.recovery)
            rows.push_back(&e);
    if (rows.empty()) {
        h << QStringLiteral("<p>No faults were logged (%1 events in events.csv).</p>").arg(m.events.size());
        return;
    }
    h << tableOpen(t) << QStringLiteral("<thead>")
      << row({QStringLiteral("Time (s)"), QStringLiteral("Wall clock"), QStringLiteral("Kind"),
              QStringLiteral("What happened")},
             true)
      << QStringLiteral("</thead><tbody>");
    for (const EventRow* e : rows)
        h << row(
            {std::isfinite(e->t_s) ? QString::number(e->t_s, 'f', 1) : QStringLiteral("–"), esc(e->wall),
             e->fault
                 ? QStringLiteral("<b>%1</b>").arg(esc(e->kind.isEmpty() ? QStringLiteral("fault") : e->kind))
                 : esc(e->kind.isEmpty() ? QStringLiteral("recovery") : e->kind),
             esc(e->message)});
    h << QStringLiteral("</tbody></table><p>%1 events in events.csv in all.</p>").arg(m.events.size());
}

QString svgInline(const ReportPlot& p) {
    QByteArray svg = plotSvg(p, 720);
    const int at = svg.indexOf("<svg");
    if (at > 0)
        svg.remove(0, at);
    return QString::fromUtf8(svg);
}

const char* webCss = R"(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; font-size: 10pt; max-width: 60em; margin: 2em auto;
       color: #111; }
h1 { font-size: 20pt; margin-bottom: 0.2em; }
h2 { font-size: 13pt; border-bottom: 1px solid #888; margin-top: 1.4em; }
table.grid { border-collapse: collapse; }
table.grid th, table.grid td { border: 1px solid #999; padding: 2px 6px; text-align: left; }
table.grid thead th { background: #e8e8e8; }
table.result { background: #eef3fb; border: 1px solid #7a9cd3; }
figure { margin: 1em 0; page-break-inside: avoid; }
figure svg { width: 100%; height: auto; }
figcaption { font-size: 9pt; color: #444; }
.meta { color: #444; }
)";

QString buildHtml(const ReportModel& m, const std::vector<ReportPlot>& plots, Target t) {
    Html h;
    h << QStringLiteral("<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\"><head>"
                        "<meta charset=\"utf-8\"/><title>%1 – %2</title>")
             .arg(esc(m.title), esc(m.sessionId));
    if (t == Target::Web)
        h << QStringLiteral("<style>") << QString::fromUtf8(webCss) << QStringLiteral("</style>");
    else
        h << QStringLiteral(
            "<style>h1 { font-size: 18pt; } h2 { font-size: 12.5pt; margin-top: 10px; } "
            "th { background-color: #e8e8e8; } table.result { background-color: #eef3fb; }</style>");
    h << QStringLiteral("</head><body>");
    h << QStringLiteral("<h1>%1</h1>").arg(esc(m.title));
    QString date = m.startTime;
    const QDateTime dt = QDateTime::fromString(m.startTime, Qt::ISODate);
    if (dt.isValid())
        date = dt.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss t"));
    h << QStringLiteral(
             "<p class=\"meta\">Session <b>%1</b> &#160;·&#160; %2 &#160;·&#160; report generated %3</p>")
             .arg(esc(m.sessionId), esc(date.isEmpty() ? QStringLiteral("date not recorded") : date),
                  QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")));
    h << QStringLiteral("<h2>Operator notes</h2><p>%1</p>")
             .arg(m.notes.isEmpty() ? QStringLiteral("<i>none</i>")
                                    : esc(m.notes).replace(QLatin1Char('\n'), QStringLiteral("<br/>")));
    resultBlock(m, h);
    methodsTable(m, h, t);
    setupTable(m, h, t);
    diagnostics(m, h);
    // On paper each plot carries its own title; a lone "Plots" heading would be stranded when the first plot
    // moves to the next page.
    if (!plots.empty() && t == Target::Web)
        h << QStringLiteral("<h2>Plots</h2>");
    for (size_t i = 0; i < plots.size(); ++i) {
        if (t == Target::Web)
            h << QStringLiteral("<figure id=\"%1\">").arg(plots[i].id) << svgInline(plots[i])
              << QStringLiteral("<figcaption>%1</figcaption></figure>").arg(esc(plots[i].caption));
        else
            h << QStringLiteral("<p>@@NSPLOT%1@@</p><p style=\"font-size:8.5pt;\">%2</p>")
                     .arg(i)
                     .arg(esc(plots[i].caption));
    }
    positionsTable(m, h, t);
    allanTable(m, h, t);
    eventsSection(m, h, t);
    if (!m.notesForReader.isEmpty()) {
        h << QStringLiteral("<h2>Notes on this report</h2><ul>");
        for (const QString& n : m.notesForReader)
            h << QStringLiteral("<li>%1</li>").arg(esc(n));
        h << QStringLiteral("</ul>");
    }
    h << QStringLiteral("</body></html>\n");
    return h.s;
}

// The inline object that paints a plot into the PDF (vectors: QPdfWriter records the paths).
constexpr int plotObjectType = QTextFormat::UserObject + 1;
constexpr int plotIndexProperty = QTextFormat::UserProperty + 1;
constexpr int plotWidthProperty = QTextFormat::UserProperty + 2;

class PlotObject : public QObject, public QTextObjectInterface {
    Q_OBJECT
    Q_INTERFACES(QTextObjectInterface)
public:
    explicit PlotObject(const std::vector<ReportPlot>& plots) : plots_(plots) {}
    QSizeF intrinsicSize(QTextDocument*, int, const QTextFormat& f) override {
        const ReportPlot& p = plots_[size_t(f.intProperty(plotIndexProperty))];
        const double w = f.doubleProperty(plotWidthProperty);
        return {w, w * p.aspect};
    }
    void drawObject(QPainter* painter, const QRectF& rect, QTextDocument*, int,
                    const QTextFormat& f) override {
        // The layout also asks for objects whose block starts on the previous page, and QCustomPlot replaces
        // the painter's clip: draw a plot only on the page it lies on.
        if (rect.top() < page_.top() - 1.0 || rect.bottom() > page_.bottom() + 1.0)
            return;
        paintPlot(plots_[size_t(f.intProperty(plotIndexProperty))], painter, rect);
    }
    void setPage(const QRectF& page) { page_ = page; }

private:
    const std::vector<ReportPlot>& plots_;
    QRectF page_;
};

bool renderPdf(const ReportModel& m, const std::vector<ReportPlot>& plots, PageSize size, QIODevice* out,
               QString* error) {
    QPdfWriter writer(out);
    writer.setPageSize(QPageSize(size == PageSize::Letter ? QPageSize::Letter : QPageSize::A4));
    writer.setPageMargins(QMarginsF(16, 14, 16, 12), QPageLayout::Millimeter);
    // 96 dpi: HTML px mean the same on paper as on screen; everything is still vector (coordinates are real).
    writer.setResolution(96);
    writer.setTitle(QStringLiteral("%1 – %2").arg(m.title, m.sessionId));
    writer.setCreator(QString::fromStdString(versionLine("northseek")));
    QPainter painter;
    if (!painter.begin(&writer)) {
        *error = QStringLiteral("cannot start the PDF writer");
        return false;
    }
    const QRectF paintRect = writer.pageLayout().paintRectPixels(writer.resolution());
    const double footerH = 30.0;
    const QSizeF body(paintRect.width(), paintRect.height() - footerH);

    QTextDocument doc;
    doc.documentLayout()->setPaintDevice(&writer);
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSizeF(9.5);
    font.setHintingPreference(QFont::PreferNoHinting);
    doc.setDefaultFont(font);
    doc.setUseDesignMetrics(true);
    doc.setDocumentMargin(0);
    PlotObject handler(plots);
    doc.documentLayout()->registerHandler(plotObjectType, &handler);
    doc.setHtml(buildHtml(m, plots, Target::Print));
    for (size_t i = 0; i < plots.size(); ++i) {
        QTextCursor c = doc.find(QStringLiteral("@@NSPLOT%1@@").arg(i));
        if (c.isNull())
            continue;
        QTextCharFormat f;
        f.setObjectType(plotObjectType);
        f.setProperty(plotIndexProperty, int(i));
        f.setProperty(plotWidthProperty, body.width() - 2.0);
        c.insertText(QString(QChar::ObjectReplacementCharacter), f);
    }
    // Laid out once, on the page size, after the edits: incremental relayout after growing the plot objects
    // left the blocks after a page-spanning table with no lines (Qt 6.4), so they were never drawn.
    doc.setPageSize(body);
    doc.markContentsDirty(0, doc.characterCount());
    const int pages = doc.pageCount();
    QFont footFont = font;
    footFont.setPointSizeF(8);
    for (int i = 0; i < pages; ++i) {
        if (i > 0 && !writer.newPage()) {
            *error = QStringLiteral("the PDF writer could not start page %1").arg(i + 1);
            return false;
        }
        painter.save();
        painter.translate(0, -i * body.height());
        handler.setPage(QRectF(0, i * body.height(), body.width(), body.height()));
        doc.drawContents(&painter, QRectF(0, i * body.height(), body.width(), body.height()));
        painter.restore();
        const double y = body.height() + 8.0;
        painter.setPen(QPen(QColor(120, 120, 120), 0.6));
        painter.drawLine(QPointF(0, y), QPointF(body.width(), y));
        painter.setFont(footFont);
        painter.setPen(QColor(60, 60, 60));
        const QRectF fr(0, y + 3, body.width(), footerH - 11);
        painter.drawText(fr, Qt::AlignLeft | Qt::AlignVCenter,
                         QStringLiteral("NorthSeek · %1 · session %2").arg(m.title, m.sessionId));
        painter.drawText(fr, Qt::AlignRight | Qt::AlignVCenter,
                         QStringLiteral("page %1 of %2").arg(i + 1).arg(pages));
    }
    painter.end();
    return true;
}

QString csvField(const QString& s) {
    if (s.contains(QLatin1Char(',')) || s.contains(QLatin1Char('"')) || s.contains(QLatin1Char('\n')))
        return QLatin1Char('"') + QString(s).replace(QLatin1Char('"'), QStringLiteral("\"\"")) +
               QLatin1Char('"');
    return s;
}

QString num(double v) {
    return std::isfinite(v) ? QString::number(v, 'g', 10) : QString();
}

// Result as `#` metadata lines (the gyro log convention), then the per-position table, in contract units.
QByteArray buildCsv(const ReportModel& m) {
    QString s;
    s += QStringLiteral("# northseek report export\n# session_id: %1\n").arg(m.sessionId);
    if (std::isfinite(m.latitude_deg))
        s += QStringLiteral("# latitude_deg: %1\n").arg(num(m.latitude_deg));
    for (const MethodResult& mr : m.methods) {
        const HeadingEstimate& e = mr.estimate;
        const QString key = QString::fromStdString(e.method);
        if (!e.valid) {
            s += QStringLiteral("# %1.error: %2\n").arg(key, QString::fromStdString(e.error));
            continue;
        }
        s += QStringLiteral("# %1.heading_deg: %2\n# %1.sigma_deg: %3\n# %1.ci95_deg: %4, %5\n")
                 .arg(key, num(e.heading_deg), num(e.sigma_deg), num(e.ci95_low_deg), num(e.ci95_high_deg));
    }
    const MethodResult* r = m.primaryResult();
    if (r) {
        const HeadingEstimate& e = r->estimate;
        s += QStringLiteral("# method: %1\n# heading_deg: %2\n# sigma_deg: %3\n# ci95_deg: %4, %5\n"
                            "# amplitude_dps: %6\n# latitude_from_amplitude_deg: %7\n")
                 .arg(QString::fromStdString(e.method), num(e.heading_deg), num(e.sigma_deg),
                      num(e.ci95_low_deg), num(e.ci95_high_deg), num(e.amplitude_dps),
                      num(e.latitude_from_amplitude_deg));
        s += QStringLiteral("position,table_deg,mean_rate_dps,sem_dps,samples,t_mid_s,residual_dps\n");
        int k = 0;
        for (const PositionMean& p : e.positions)
            s += QStringLiteral("%1,%2,%3,%4,%5,%6,%7\n")
                     .arg(k++)
                     .arg(num(p.table_deg), num(p.mean_rate_dps), num(p.sem_dps))
                     .arg(p.samples)
                     .arg(num(p.t_mid_s), num(p.residual_dps));
    } else if (m.allan.fitOk) {
        const NoiseModel& n = m.allan.model;
        const NoiseModel& g = m.allan.sigma;
        s += QStringLiteral("term,value,sigma,unit\n");
        s += QStringLiteral("quantization,%1,%2,deg\n").arg(num(n.quantization_deg), num(g.quantization_deg));
        s += QStringLiteral("arw,%1,%2,deg/sqrt(h)\n")
                 .arg(num(n.arw_deg_per_sqrt_h), num(g.arw_deg_per_sqrt_h));
        s += QStringLiteral("bias_instability,%1,%2,deg/h\n")
                 .arg(num(n.bias_instability_deg_per_h), num(g.bias_instability_deg_per_h));
        s += QStringLiteral("rrw,%1,%2,deg/h/sqrt(h)\n")
                 .arg(num(n.rrw_deg_per_h_per_sqrt_h), num(g.rrw_deg_per_h_per_sqrt_h));
        s += QStringLiteral("rate_ramp,%1,%2,deg/h^2\n")
                 .arg(num(n.rate_ramp_deg_per_h2), num(g.rate_ramp_deg_per_h2));
    }
    Q_UNUSED(csvField);
    return s.toUtf8();
}

QJsonObject allanJson(const AllanSummary& a) {
    QJsonObject o;
    o.insert(QStringLiteral("deviation"), a.deviation);
    o.insert(QStringLiteral("tau_s"), recording::jsonArray(a.tau));
    o.insert(QStringLiteral("dev"), recording::jsonArray(a.dev));
    o.insert(QStringLiteral("ci_low"), recording::jsonArray(a.ciLow));
    o.insert(QStringLiteral("ci_high"), recording::jsonArray(a.ciHigh));
    if (a.fitOk) {
        o.insert(QStringLiteral("noise"), recording::noiseModelToJson(a.model));
        o.insert(QStringLiteral("noise_sigma"), recording::noiseModelToJson(a.sigma));
    } else {
        o.insert(QStringLiteral("error"), a.message);
    }
    return o;
}

// The analyze JSON (ARCHITECTURE.md): the headline method's object at the top, every method under "methods".
QByteArray buildJson(const ReportModel& m) {
    QJsonObject top;
    if (const MethodResult* r = m.primaryResult())
        top = r->json;
    QJsonArray methods;
    for (const MethodResult& mr : m.methods) {
        QJsonObject o = mr.json;
        o.insert(QStringLiteral("source"),
                 mr.recorded ? QStringLiteral("session.json") : QStringLiteral("recomputed"));
        methods.append(o);
    }
    top.insert(QStringLiteral("methods"), methods);
    top.insert(QStringLiteral("session_id"), m.sessionId);
    top.insert(QStringLiteral("latitude_deg"), recording::jsonNumber(m.latitude_deg));
    if (m.allan.ok || m.isStatic)
        top.insert(QStringLiteral("allan"), allanJson(m.allan));
    return QJsonDocument(top).toJson(QJsonDocument::Indented);
}

// Every output is opened first (so a bad path fails before any work) and committed at the end (atomic).
struct Output {
    QString path;
    std::unique_ptr<QSaveFile> file;
};

bool openOutput(Output* o, QString* error) {
    o->file = std::make_unique<QSaveFile>(o->path);
    const QFileInfo info(o->path);
    if (info.exists() && info.isDir()) {
        *error = QStringLiteral("cannot write %1: it is a folder").arg(o->path);
        return false;
    }
    if (!info.absoluteDir().exists()) {
        *error =
            QStringLiteral("cannot write %1: folder %2 does not exist").arg(o->path, info.absolutePath());
        return false;
    }
    if (!o->file->open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("cannot write %1: %2").arg(o->path, o->file->errorString());
        return false;
    }
    return true;
}

bool commitOutput(Output* o, const QByteArray& bytes, QString* error) {
    if (o->file->write(bytes) != bytes.size() || !o->file->commit()) {
        *error = QStringLiteral("cannot write %1: %2").arg(o->path, o->file->errorString());
        return false;
    }
    return true;
}

} // namespace

bool writeReport(const QString& sessionDir, const ReportOptions& options, QString* error) {
    QString scratch;
    QString* err = error ? error : &scratch;
    auto progress = [&](double f, const QString& what) {
        if (options.progress)
            options.progress(f, what);
    };
    Output pdf{options.pdfPath, {}}, html{options.htmlPath, {}}, csv{options.csvPath, {}},
        json{options.jsonPath, {}};
    Output* outs[] = {&pdf, &html, &csv, &json};
    bool any = !options.plotsDir.isEmpty();
    for (Output* o : outs) {
        if (o->path.isEmpty())
            continue;
        any = true;
        if (!openOutput(o, err))
            return false;
    }
    if (!any) {
        *err = QStringLiteral("nothing to write (give a PDF, HTML, CSV, JSON or plots output)");
        return false;
    }
    if (!options.plotsDir.isEmpty() && !QDir().mkpath(options.plotsDir)) {
        *err = QStringLiteral("cannot create the plots folder %1").arg(options.plotsDir);
        return false;
    }

    ReportModel model;
    if (!loadReportModel(sessionDir, &model, err, [&](double f, const QString& w) { progress(0.6 * f, w); }))
        return false;
    if (!options.title.isEmpty())
        model.title = options.title;
    progress(0.6, QStringLiteral("drawing plots"));
    const std::vector<ReportPlot> plots = buildPlots(model);

    if (pdf.file) {
        progress(0.65, QStringLiteral("writing the PDF"));
        QBuffer buffer;
        buffer.open(QIODevice::WriteOnly);
        if (!renderPdf(model, plots, options.pageSize, &buffer, err))
            return false;
        buffer.close();
        if (!commitOutput(&pdf, buffer.data(), err))
            return false;
    }
    if (html.file) {
        progress(0.8, QStringLiteral("writing the HTML"));
        if (!commitOutput(&html, buildHtml(model, plots, Target::Web).toUtf8(), err))
            return false;
    }
    if (csv.file && !commitOutput(&csv, buildCsv(model), err))
        return false;
    if (json.file && !commitOutput(&json, buildJson(model), err))
        return false;
    if (!options.plotsDir.isEmpty()) {
        progress(0.9, QStringLiteral("exporting plots"));
        const QDir dir(options.plotsDir);
        for (const ReportPlot& p : plots)
            if (!exportPlot(p, dir.filePath(p.id + QLatin1Char('.') + plotFormatName(options.plotFormat)),
                            options.plotFormat, err))
                return false;
    }
    progress(1.0, QStringLiteral("done"));
    return true;
}

} // namespace northseek::report

#include "report_document.moc"
