#include "widgets/report/report_text.h"

#include "core/math/units.h"
#include "core/stream/heading_estimate.h"
#include "widgets/report/report_model.h"

#include <cmath>

namespace northseek::report {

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

// Rates are shown in deg/h in tables (the Earth rate is about 15 deg/h); files keep deg/s, the contract unit.
QString dph(double dps, int decimals) {
    if (!std::isfinite(dps))
        return QStringLiteral("–");
    return QString::number(units::degPerSToDegPerH(dps), 'f', decimals);
}

QString tableOpen() {
    // QTextDocument reads the attributes, browsers the CSS; both give a ruled table across the page.
    return QStringLiteral(
        "<table class=\"grid\" width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\">");
}

QString row(const QStringList& cells, bool header) {
    const QString tag = header ? QStringLiteral("th") : QStringLiteral("td");
    QString r = QStringLiteral("<tr>");
    for (const QString& c : cells)
        r += QStringLiteral("<%1>%2</%1>").arg(tag, c);
    return r + QStringLiteral("</tr>");
}

QString kvRow(const QString& key, const QString& value) {
    return QStringLiteral("<tr><th align=\"left\" width=\"28%\">%1</th><td>%2</td></tr>").arg(key, value);
}

} // namespace northseek::report
