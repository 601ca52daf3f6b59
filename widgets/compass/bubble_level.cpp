#include "widgets/compass/bubble_level.h"
#include "widgets/i18n/analysis_text.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <QPolygonF>
#include <QStringList>

#include <algorithm>
#include <cmath>

namespace northseek::widgets {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Decimals the uncertainty supports: the first significant digit of sigma, one to four places.
int decimalsFor(double sigma) {
    if (!(sigma > 0.0) || !std::isfinite(sigma))
        return 2;
    return std::clamp(static_cast<int>(std::ceil(-std::log10(sigma))), 1, 4);
}

QString valueWithSigma(double value, double sigma, const QString& unit) {
    const QLocale l;
    const int dp = decimalsFor(sigma);
    if (!std::isfinite(sigma))
        return l.toString(value, 'f', dp) + unit;
    return QStringLiteral("%1%3 ± %2%3").arg(l.toString(value, 'f', dp), l.toString(sigma, 'f', dp), unit);
}
} // namespace

BubbleLevel::BubbleLevel(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    hide();
    updateTexts();
}

void BubbleLevel::setTilt(const TiltEstimate& tilt) {
    tilt_ = tilt;
    // No tilt and no reason: the stream has no accelerometers, so there is nothing to level.
    shown_ = tilt.valid || !tilt.error.empty();
    setVisible(shown_);
    updateTexts();
    update();
}

// Four lines of text beside a level as tall as they are.
QSize BubbleLevel::sizeHint() const {
    const int h = static_cast<int>(std::ceil(4 * QFontMetricsF(font()).height())) + 6;
    return {260, h};
}
QSize BubbleLevel::minimumSizeHint() const {
    return {150, sizeHint().height()};
}

void BubbleLevel::clear() {
    setTilt(TiltEstimate{});
}

QPointF BubbleLevel::bubbleOffset() const {
    if (!tilt_.valid || !std::isfinite(tilt_.deg) || !std::isfinite(tilt_.azimuth_deg))
        return {0.0, 0.0};
    const double r = std::min(std::fabs(tilt_.deg) / kFullScaleDeg, 1.0);
    const double a = tilt_.azimuth_deg * kPi / 180.0;
    return {r * std::sin(a), r * std::cos(a)};
}

QString BubbleLevel::magnitudeText() const {
    if (!shown_)
        return QString();
    if (!tilt_.valid)
        return tr("Tilt: %1").arg(analysisMessageText(QString::fromStdString(tilt_.error)));
    return tr("Tilt %1").arg(valueWithSigma(tilt_.deg, tilt_.sigma_deg, QStringLiteral("°")));
}

QString BubbleLevel::arcMinutesText() const {
    // Under a degree the levelling screws are turned in arc-minutes.
    if (!tilt_.valid || !(tilt_.deg < 1.0))
        return QString();
    return valueWithSigma(tilt_.deg * 60.0, tilt_.sigma_deg * 60.0, QStringLiteral("′"));
}

QString BubbleLevel::azimuthText() const {
    if (!tilt_.valid)
        return QString();
    if (!std::isfinite(tilt_.azimuth_deg))
        return tr("no direction (the tilt is within its noise)");
    return tr("toward %1")
        .arg(valueWithSigma(tilt_.azimuth_deg, tilt_.azimuth_sigma_deg, QStringLiteral("°")));
}

QString BubbleLevel::stateText() const {
    if (!tilt_.valid)
        return QString();
    const QLocale l;
    const int dp = decimalsFor(tilt_.correction_sigma_deg > 0.0 ? tilt_.correction_sigma_deg : 1e-3);
    const QString by = l.toString(tilt_.heading_correction_deg, 'f', std::clamp(dp, 2, 3));
    return tilt_.applied ? tr("Levelled: heading moved %1°").arg(by)
                         : tr("Not levelled: levelling would move the heading %1°").arg(by);
}

void BubbleLevel::updateTexts() {
    if (!shown_) {
        setToolTip(QString());
        return;
    }
    // The lines in full (the widget elides them to its width) and how to read the drawing.
    QStringList lines{magnitudeText()};
    for (const QString& t : {arcMinutesText(), azimuthText(), stateText()})
        if (!t.isEmpty())
            lines << t;
    lines << tr("Tilt of the table axis from the accelerometers. North (the red notch) is up; the bubble "
                "sits toward the "
                "azimuth the axis' top end leans to, %1° at the rim.")
                 .arg(QLocale().toString(kFullScaleDeg, 'f', 0));
    setToolTip(lines.join(QLatin1Char('\n')));
}

void BubbleLevel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange) {
        updateTexts();
        update();
    }
    QWidget::changeEvent(event);
}

void BubbleLevel::paintEvent(QPaintEvent*) {
    if (!shown_)
        return;
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette pal = palette();
    const bool dark = pal.color(QPalette::Window).lightness() < 128;
    const QColor fg = pal.color(QPalette::WindowText);
    const QColor glass = pal.color(QPalette::Base);
    const QColor warn = dark ? QColor(255, 170, 85) : QColor(215, 120, 0);
    const QColor bubble = dark ? QColor(120, 220, 130) : QColor(40, 160, 70);

    // The level: a square on the left, as tall as the widget.
    const double side = std::max(20.0, height() - 6.0);
    const QPointF c(3.0 + side / 2.0, height() / 2.0);
    const double r = side / 2.0 - 2.0;
    p.setPen(QPen(fg, 1.2));
    p.setBrush(glass);
    p.drawEllipse(c, r, r);
    QColor faint = fg;
    faint.setAlpha(110);
    p.setPen(QPen(faint, 1.0));
    p.drawLine(QPointF(c.x() - r, c.y()), QPointF(c.x() + r, c.y()));
    p.drawLine(QPointF(c.x(), c.y() - r), QPointF(c.x(), c.y() + r));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, r / 2.0, r / 2.0); // half a degree
    // North: a red notch at the top of the rim, as on the compass card (a letter would sit on a bubble
    // leaning north in a level this small).
    const QColor northRed = dark ? QColor(255, 110, 110) : QColor(205, 30, 40);
    p.setPen(Qt::NoPen);
    p.setBrush(northRed);
    const double n = std::max(3.0, r * 0.16);
    p.drawPolygon(QPolygonF({QPointF(c.x() - n, c.y() - r - 1.0), QPointF(c.x() + n, c.y() - r - 1.0),
                             QPointF(c.x(), c.y() - r + 1.6 * n)}));
    if (tilt_.valid) {
        const QPointF o = bubbleOffset();
        const QPointF b(c.x() + o.x() * r, c.y() - o.y() * r);
        const bool beyond = std::fabs(tilt_.deg) > kFullScaleDeg;
        const QColor fill = beyond ? warn : bubble;
        const double br = std::max(3.0, r * 0.2);
        p.setPen(QPen(fill.darker(130), 1.0));
        QColor f = fill;
        f.setAlpha(200);
        p.setBrush(f);
        p.drawEllipse(b, br, br);
        // Its 1-sigma, where it is big enough to see.
        const double sr = tilt_.sigma_deg / kFullScaleDeg * r;
        if (std::isfinite(sr) && sr > 1.5) {
            p.setBrush(Qt::NoBrush);
            p.setPen(QPen(fill, 1.0, Qt::DashLine));
            p.drawEllipse(b, std::min(sr, r), std::min(sr, r));
        }
    }

    // The numbers on the right, each line elided to the room there is.
    p.setFont(font());
    const QFontMetricsF fm(font());
    const double x0 = 3.0 + side + 8.0, w = width() - x0 - 2.0;
    if (w < 20.0)
        return;
    const QString minutes = arcMinutesText();
    const QString lines[4] = {magnitudeText(), minutes.isEmpty() ? QString() : QStringLiteral("= ") + minutes,
                              azimuthText(), stateText()};
    const double lineH = fm.height();
    const int count = static_cast<int>(
        std::count_if(std::begin(lines), std::end(lines), [](const QString& t) { return !t.isEmpty(); }));
    double y = std::max(0.0, (height() - count * lineH) / 2.0);
    for (int i = 0; i < 4; ++i) {
        if (lines[i].isEmpty())
            continue;
        // A heading left unlevelled (--level off) is said in the warning colour.
        const bool warning = i == 3 && !tilt_.applied;
        p.setPen(warning ? warn : fg);
        p.drawText(QRectF(x0, y, w, lineH), Qt::AlignLeft | Qt::AlignVCenter,
                   fm.elidedText(lines[i], Qt::ElideRight, w));
        y += lineH;
    }
}

} // namespace northseek::widgets
