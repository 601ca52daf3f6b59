#include "widgets/plots/plot_widget.h"
#include "widgets/plots/plot_internal.h"

#include "widgets/plots/plot_export.h"

#include <QEvent>
#include <QFileDialog>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPicture>
#include <QPointer>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace northseek::widgets {

PlotColors plotColors(bool dark) {
    PlotColors c;
    if (dark) {
        c.background = QColor(26, 28, 31);
        c.foreground = QColor(225, 228, 232);
        c.grid = QColor(70, 75, 82);
        c.subGrid = QColor(45, 48, 53);
        c.legendBackground = QColor(37, 40, 44, 220);
        c.raw = QColor(120, 140, 170);
        c.filtered = QColor(111, 178, 255);
        c.rawY = QColor(205, 145, 90, 190);
        c.rawZ = QColor(105, 175, 120, 190);
        c.filteredY = QColor(255, 165, 70);
        c.filteredZ = QColor(120, 220, 130);
        c.angle = QColor(205, 160, 255);
        c.fit = QColor(255, 110, 110);
        c.model = QColor(235, 235, 235);
        c.measured = QColor(111, 178, 255);
        c.predicted = QColor(255, 170, 85);
        c.target = QColor(100, 220, 110);
        c.truth = QColor(190, 190, 190);
        c.moveShade = QColor(255, 150, 40, 55);
        c.settleShade = QColor(255, 225, 60, 45);
        c.dwellShade = QColor(80, 200, 110, 38);
        c.band = QColor(111, 178, 255, 70);
        c.terms[0] = QColor(200, 150, 255);
        c.terms[1] = QColor(100, 220, 110);
        c.terms[2] = QColor(255, 170, 85);
        c.terms[3] = QColor(255, 110, 110);
        c.terms[4] = QColor(210, 170, 140);
    } else {
        c.background = Qt::white;
        c.foreground = QColor(32, 33, 36);
        c.grid = QColor(205, 208, 212);
        c.subGrid = QColor(236, 237, 239);
        c.legendBackground = QColor(255, 255, 255, 225);
        c.raw = QColor(150, 170, 200);
        c.filtered = QColor(20, 80, 190);
        c.rawY = QColor(240, 175, 120, 190);
        c.rawZ = QColor(140, 200, 150, 190);
        c.filteredY = QColor(210, 95, 0);
        c.filteredZ = QColor(25, 135, 55);
        c.angle = QColor(125, 70, 190);
        c.fit = QColor(205, 30, 40);
        c.model = QColor(40, 40, 40);
        c.measured = QColor(20, 100, 190);
        c.predicted = QColor(230, 110, 0);
        c.target = QColor(30, 150, 50);
        c.truth = QColor(110, 110, 110);
        c.moveShade = QColor(255, 140, 0, 45);
        c.settleShade = QColor(240, 200, 0, 45);
        c.dwellShade = QColor(50, 170, 80, 28);
        c.band = QColor(20, 100, 190, 50);
        c.terms[0] = QColor(140, 80, 190);
        c.terms[1] = QColor(30, 150, 50);
        c.terms[2] = QColor(230, 110, 0);
        c.terms[3] = QColor(205, 30, 40);
        c.terms[4] = QColor(140, 86, 75);
    }
    return c;
}

// One timer for all plots: plots mark themselves pending, each tick replots every pending plot once.
class ReplotScheduler : public QObject {
public:
    static ReplotScheduler& instance() {
        static ReplotScheduler* s =
            new ReplotScheduler; // lives as long as the process: no static-order issues
        return *s;
    }
    void add(PlotWidget* w) {
        if (std::find(pending_.begin(), pending_.end(), w) == pending_.end())
            pending_.push_back(w);
        if (!timer_.isActive())
            timer_.start();
    }
    void remove(PlotWidget* w) {
        pending_.erase(std::remove(pending_.begin(), pending_.end(), w), pending_.end());
    }

private:
    ReplotScheduler() {
        timer_.setInterval(1000 / PlotWidget::maxRefreshHz + 1);
        timer_.setSingleShot(true);
        QObject::connect(&timer_, &QTimer::timeout, [this] {
            std::vector<PlotWidget*> now;
            now.swap(pending_);
            for (PlotWidget* w : now)
                w->flushReplot();
        });
    }
    QTimer timer_;
    std::vector<PlotWidget*> pending_;
};

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    plot_->setNoAntialiasingOnDrag(true);
    plot_->setPlottingHint(QCP::phCacheLabels, true);
    plot_->plotLayout()->setMargins(QMargins(4, 4, 4, 2)); // keeps the legend row off the widget's edge
    connect(plot_, &QCustomPlot::beforeReplot, this, [this] {
        if (!rendering_) {
            fitLegend(plot_->width());
            prepareData(dataWidthPx());
        }
    });
    // The cursor readout: drawn on the top layer, not clipped to one axis rect, hidden until the mouse moves.
    cursor_ = new QCPItemText(plot_);
    cursor_->setClipToAxisRect(false);
    cursor_->position->setType(QCPItemPosition::ptAbsolute);
    cursor_->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
    cursor_->setPadding(QMargins(4, 2, 4, 2));
    cursor_->setVisible(false);
    plot_->setMouseTracking(true);
    connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) { showCursorAt(e->pos()); });
    plot_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(plot_, &QCustomPlot::customContextMenuRequested, this, &PlotWidget::showExportMenu);
}

void PlotWidget::showCursorAt(const QPoint& pixel) {
    QCPAxisRect* r = plot_->axisRectAt(pixel);
    const bool inside = r && r->rect().contains(pixel);
    if (!inside) {
        if (cursor_->visible()) {
            cursor_->setVisible(false);
            requestReplot();
        }
        return;
    }
    const QLocale l;
    auto value = [&l](const QCPAxis* a, double px) {
        const double v = a->pixelToCoord(px);
        // Enough digits for the axis' span: three significant figures of the visible range.
        const double span = std::fabs(a->range().size());
        const int decimals =
            span > 0 ? std::clamp(2 - static_cast<int>(std::floor(std::log10(span))), 0, 6) : 3;
        return a->scaleType() == QCPAxis::stLogarithmic ? l.toString(v, 'g', 3)
                                                        : l.toString(v, 'f', decimals);
    };
    const QCPAxis* x = r->axis(QCPAxis::atBottom);
    const QCPAxis* y = r->axis(QCPAxis::atLeft);
    QString text = QStringLiteral("x %1   y %2").arg(value(x, pixel.x()), value(y, pixel.y()));
    if (QCPAxis* y2 = r->axis(QCPAxis::atRight); y2 && y2->visible() && !y2->label().isEmpty())
        text += QStringLiteral("   y₂ %1").arg(value(y2, pixel.y()));
    const PlotColors c = plotColors(isDark());
    cursor_->setColor(c.foreground);
    cursor_->setBrush(c.legendBackground);
    cursor_->setPen(detail::pen(c.grid, 1));
    cursor_->setFont(font());
    cursor_->setText(text);
    cursor_->position->setCoords(r->right() - 2, r->top() + 2);
    cursor_->setVisible(true);
    requestReplot();
}

QString PlotWidget::cursorText() const {
    return cursor_->visible() ? cursor_->text() : QString();
}

void PlotWidget::showExportMenu(const QPoint& pixel) {
    QMenu menu(this);
    const QString base = objectName().isEmpty() ? QStringLiteral("plot") : objectName();
    menu.addAction(tr("Save as PNG…"), this, [this, base] {
        const QString f = QFileDialog::getSaveFileName(
            this, tr("Save plot as PNG"), base + QStringLiteral(".png"), tr("PNG images (*.png)"));
        QString err;
        if (!f.isEmpty() && !savePlotPng(*this, f, &err))
            QMessageBox::warning(this, tr("Save plot"), err);
    });
    menu.addAction(tr("Save data as CSV…"), this, [this, base] {
        const QString f = QFileDialog::getSaveFileName(
            this, tr("Save plot data as CSV"), base + QStringLiteral(".csv"), tr("CSV files (*.csv)"));
        QString err;
        if (!f.isEmpty() && !savePlotCsv(*this, f, &err))
            QMessageBox::warning(this, tr("Save plot"), err);
    });
    menu.exec(plot_->mapToGlobal(pixel));
}

PlotWidget::~PlotWidget() {
    ReplotScheduler::instance().remove(this);
}

void PlotWidget::fitLegend(int widthPx) {
    // A legend row above the plot wraps into as many columns as fit, so no entry is cut off in a narrow dock.
    QCPLegend* legend = plot_->legend;
    if (!legend || !legend->visible())
        return;
    int widest = 60;
    for (int i = 0; i < legend->itemCount(); ++i)
        if (QCPAbstractLegendItem* item = legend->item(i))
            widest = std::max(widest, item->minimumOuterSizeHint().width());
    const int columns = std::max(1, (widthPx - 12) / (widest + legend->columnSpacing()));
    if (legend->wrap() != columns) {
        legend->setWrap(columns);
        legend->setFillOrder(legend->fillOrder(), true); // re-flows the existing entries
    }
}

int PlotWidget::dataWidthPx() const {
    if (rendering_)
        return renderWidthPx_;
    const int w =
        plot_->axisRect() && plot_->axisRect()->width() > 20 ? plot_->axisRect()->width() : plot_->width();
    return std::max(50, static_cast<int>(std::lround(w * devicePixelRatioF())));
}

bool PlotWidget::isDark() const {
    switch (scheme_) {
    case PlotScheme::Light:
        return false;
    case PlotScheme::Dark:
        return true;
    case PlotScheme::Auto:
        break;
    }
    return palette().color(QPalette::Window).lightness() < 128;
}

void PlotWidget::setColorScheme(PlotScheme scheme) {
    scheme_ = scheme;
    restyle();
}

void PlotWidget::restyle() {
    const PlotColors c = plotColors(isDark());
    plot_->setBackground(c.background);
    applyColors(c);
    requestReplot();
}

void PlotWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::PaletteChange && scheme_ == PlotScheme::Auto)
        restyle();
    else if (event->type() == QEvent::FontChange)
        restyle();
    else if (event->type() == QEvent::LanguageChange) {
        retranslate();
        requestReplot();
    }
    QWidget::changeEvent(event);
}

void PlotWidget::requestReplot() {
    pending_ = true;
    ReplotScheduler::instance().add(this);
}

void PlotWidget::flushReplot() {
    if (!pending_)
        return;
    pending_ = false;
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotWidget::replotNow() {
    pending_ = false;
    if (!isVisible() && plot_->size() != size())
        plot_->resize(size()); // never shown: the layout has not sized the plot yet

    ReplotScheduler::instance().remove(this);
    plot_->replot(QCustomPlot::rpImmediateRefresh);
}

void PlotWidget::renderTo(QPainter& painter, const QRectF& target) {
    if (target.width() < 1.0 || target.height() < 1.0)
        return;
    // Lay the plot out at the size it has on paper in 96-dpi pixels, so fonts keep their size in points on
    // any device (a 1200-dpi PDF writer just scales the vectors up).
    const double dpi = painter.device() ? painter.device()->logicalDpiX() : 96.0;
    const double scale = std::max(0.05, dpi / 96.0);
    const int w = std::max(50, static_cast<int>(std::lround(target.width() / scale)));
    const int h = std::max(50, static_cast<int>(std::lround(target.height() / scale)));
    QPicture picture;
    const bool cursorShown = cursor_->visible(); // a readout is for the screen, not for paper or a PNG
    cursor_->setVisible(false);
    {
        QCPPainter p;
        p.begin(&picture);
        p.setMode(QCPPainter::pmVectorized);
        p.setMode(QCPPainter::pmNoCaching);
        rendering_ = true;
        renderWidthPx_ = w;
        fitLegend(w);
        prepareData(w);
        plot_->toPainter(&p, w, h);
        p.end();
        rendering_ = false;
    }
    cursor_->setVisible(cursorShown);
    painter.save();
    painter.translate(target.topLeft());
    painter.scale(target.width() / w, target.height() / h);
    painter.setClipRect(QRectF(0, 0, w, h), Qt::IntersectClip);
    painter.drawPicture(0, 0, picture);
    painter.restore();
    fitLegend(plot_->width());
    prepareData(dataWidthPx()); // back to the on-screen decimation
}

QImage PlotWidget::toImage(const QSize& size, double devicePixelRatio) {
    const double dpr = std::max(0.25, devicePixelRatio);
    QImage img(QSize(static_cast<int>(std::lround(size.width() * dpr)),
                     static_cast<int>(std::lround(size.height() * dpr))),
               QImage::Format_ARGB32_Premultiplied);
    img.setDevicePixelRatio(dpr);
    img.fill(plotColors(isDark()).background);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    renderTo(p, QRectF(QPointF(0, 0), QSizeF(size)));
    p.end();
    return img;
}

namespace detail {

QVector<double> Ticker125::createTickVector(double, const QCPRange& range) {
    QVector<double> ticks;
    if (!(range.lower > 0.0) || !(range.upper > range.lower))
        return ticks;
    const int k0 = static_cast<int>(std::floor(std::log10(range.lower))) - 1;
    const int k1 = static_cast<int>(std::ceil(std::log10(range.upper))) + 1;
    const double steps[3] = {1.0, 2.0, 5.0};
    for (int k = k0; k <= k1; ++k)
        for (double m : steps) {
            const double v = m * std::pow(10.0, k);
            if (v >= range.lower * 0.999 && v <= range.upper * 1.001)
                ticks.push_back(v);
        }
    // Too dense for the axis (see setTickCount): 1-5-10, then decades only.
    if (ticks.size() > tickCount() + 2) {
        QVector<double> thinned;
        for (double v : ticks) {
            const double m = v / std::pow(10.0, std::floor(std::log10(v) + 1e-9));
            if (std::fabs(m - 1.0) < 1e-6 || std::fabs(m - 5.0) < 1e-6)
                thinned.push_back(v);
        }
        ticks = thinned;
    }
    if (ticks.size() > tickCount() + 2) {
        QVector<double> decades;
        for (double v : ticks)
            if (std::fabs(std::log10(v) - std::round(std::log10(v))) < 1e-9)
                decades.push_back(v);
        return decades;
    }
    return ticks;
}

QString Ticker125::getTickLabel(double tick, const QLocale& locale, QChar, int) {
    return locale.toString(tick, 'g', 3);
}

QString TickerWrap360::getTickLabel(double tick, const QLocale& locale, QChar formatChar, int precision) {
    double w = std::fmod(tick, 360.0);
    if (w < 0)
        w += 360.0;
    if (w > 359.9999)
        w = 0.0;
    return QCPAxisTicker::getTickLabel(w, locale, formatChar, precision);
}

QPen pen(const QColor& colour, double width, Qt::PenStyle style) {
    QPen p(colour, width, style);
    p.setCapStyle(Qt::FlatCap);
    p.setJoinStyle(Qt::RoundJoin);
    return p;
}

void styleAxis(QCPAxis* axis, const PlotColors& c, const QFont& font) {
    axis->setBasePen(pen(c.foreground, 1));
    axis->setTickPen(pen(c.foreground, 1));
    axis->setSubTickPen(pen(c.foreground, 1));
    axis->setTickLabelColor(c.foreground);
    axis->setLabelColor(c.foreground);
    axis->setTickLabelFont(font);
    QFont lf = font;
    lf.setPointSizeF(font.pointSizeF() > 0 ? font.pointSizeF() * 1.05 : 10.0);
    axis->setLabelFont(lf);
    axis->grid()->setPen(pen(c.grid, 1, Qt::DotLine));
    axis->grid()->setSubGridPen(pen(c.subGrid, 1, Qt::DotLine));
    axis->grid()->setZeroLinePen(pen(c.grid, 1));
}

void styleAxisRect(QCPAxisRect* rect, const PlotColors& c, const QFont& font) {
    for (QCPAxis* a : rect->axes())
        styleAxis(a, c, font);
}

void placeLegendAbove(QCustomPlot* p, int wrap, const QMargins& margins) {
    p->legend->setVisible(true);
    p->plotLayout()->insertRow(0);
    p->plotLayout()->addElement(0, 0, p->legend);
    p->legend->setFillOrder(QCPLegend::foColumnsFirst);
    if (wrap > 0)
        p->legend->setWrap(wrap);
    p->plotLayout()->setRowStretchFactor(0, 0.001);
    p->legend->setMargins(margins);
    // The legend shares its layout column with the axes, and an empty legend's size hint is its margins: that
    // capped the column, and a plot with no data yet drew its axes in a 130-px corner of the dock. A maximum
    // width far beyond any screen never caps (QWIDGETSIZE_MAX itself, or anything near it once QCustomPlot
    // adds the margins, would mean "use the hint" again).
    p->legend->setMaximumSize(1 << 20, QWIDGETSIZE_MAX);
}

void styleLegend(QCPLegend* legend, const PlotColors& c, const QFont& font) {
    legend->setBrush(QBrush(c.legendBackground));
    legend->setBorderPen(pen(c.grid, 1));
    legend->setTextColor(c.foreground);
    legend->setFont(font);
    legend->setIconSize(22, 12);
}

void orderLegend(QCustomPlot* p, std::initializer_list<QCPAbstractPlottable*> order) {
    std::vector<QCPAbstractPlottable*> now, want;
    for (int i = 0; i < p->legend->itemCount(); ++i)
        if (auto* item = qobject_cast<QCPPlottableLegendItem*>(p->legend->item(i)))
            now.push_back(item->plottable());
    for (QCPAbstractPlottable* g : order)
        if (p->legend->hasItemWithPlottable(g))
            want.push_back(g);
    if (now == want)
        return;
    for (QCPAbstractPlottable* g : want)
        g->removeFromLegend();
    for (QCPAbstractPlottable* g : want)
        g->addToLegend();
}

void setGraphData(QCPGraph* graph, const std::vector<double>& keys, const std::vector<double>& values) {
    QVector<double> k(static_cast<int>(keys.size())), v(static_cast<int>(values.size()));
    std::copy(keys.begin(), keys.end(), k.begin());
    std::copy(values.begin(), values.end(), v.begin());
    graph->setData(k, v, true);
}

} // namespace detail

} // namespace northseek::widgets
