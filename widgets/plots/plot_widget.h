#pragma once
// Base of the NorthSeek plots: a QCustomPlot inside a QWidget, a colour scheme that follows the light/dark
// theme, one process-wide refresh timer (at most 30 Hz) that coalesces replot requests of all plots, and
// vector rendering onto any QPainter (PDF, SVG, printer, image) for the report writer. qcustomplot.h is
// included only by the .cpp files; code outside widgets/plots needs only this header.
#include <QColor>
#include <QWidget>

class QCustomPlot;
class QCPItemText;
class QPainter;

namespace northseek::widgets {

enum class PlotScheme { Auto, Light, Dark }; // Auto follows the widget's palette (the application theme)

// Colours chosen to stay distinguishable (and readable) on both a white and a near-black background.
struct PlotColors {
    QColor background, foreground, grid, subGrid, legendBackground;
    QColor raw, filtered, angle, fit, model, measured, predicted, target, truth;
    // A three-axis IMU's y and z gyros (issue 17): raw, filtered, and their points and fit against the table
    // angle; hues apart from x's blue in both themes.
    QColor rawY, rawZ, filteredY, filteredZ;
    QColor moveShade, settleShade, dwellShade, band;
    QColor terms[5]; // quantization, ARW, bias instability, RRW, rate ramp
};
PlotColors plotColors(bool dark);

class PlotWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int maxRefreshHz = 30;

    explicit PlotWidget(QWidget* parent = nullptr);
    ~PlotWidget() override;

    // Draws the plot as vectors into `target` (in the painter's coordinates), laid out for that size. Works
    // on a plot that was never shown (offscreen, PDF export). Data is re-decimated for the target's width.
    void renderTo(QPainter& painter, const QRectF& target);
    // Raster rendering of the same, for tests and quick exports.
    QImage toImage(const QSize& size, double devicePixelRatio = 1.0);

    void setColorScheme(PlotScheme scheme);
    PlotScheme colorScheme() const { return scheme_; }
    bool isDark() const;

    // Asks for a redraw; all plots share one timer, so a burst of requests costs one replot per plot per
    // tick.
    void requestReplot();
    // Redraws now (synchronously), e.g. before grabbing or in tests.
    void replotNow();
    // Removes all data.
    virtual void clear() = 0;

    QCustomPlot* customPlot() const { return plot_; } // for tests and special needs; prefer the typed methods

    // The cursor readout: the axis values under the mouse pointer, in the plot's corner ("" when the pointer
    // is outside every axis rect). showCursorAt does what a mouse move there does.
    void showCursorAt(const QPoint& pixel);
    QString cursorText() const;

    QSize sizeHint() const override { return {640, 360}; }
    // Small enough for a 1024x600 screen with the docks around it.
    QSize minimumSizeHint() const override { return {220, 140}; }

protected:
    // Called just before every replot with the pixel width of the data area: re-decimate here when needed.
    virtual void prepareData(int widthPx) { (void)widthPx; }
    // Sets all pens, brushes and fonts from the colours; called on construction and on every theme change.
    virtual void applyColors(const PlotColors& colors) = 0;
    // Re-sets every user-visible text (labels, legend names) after a language change.
    virtual void retranslate() {}
    // Call from subclass constructors once their plottables exist.
    void restyle();
    void changeEvent(QEvent* event) override;
    int dataWidthPx() const;

private:
    friend class ReplotScheduler;
    void flushReplot();
    void fitLegend(int widthPx);

    void showExportMenu(const QPoint& pixel); // right click: Save as PNG / Save data as CSV

    QCustomPlot* plot_ = nullptr;
    QCPItemText* cursor_ = nullptr;
    PlotScheme scheme_ = PlotScheme::Auto;
    bool pending_ = false;
    bool rendering_ = false;
    int renderWidthPx_ = 0;
};

} // namespace northseek::widgets
