#pragma once
// The table tilt as a bubble level (issue 17 item 5, METHOD.md section 3.11): the tilt of the table axis
// the accelerometers measured, its magnitude and azimuth with their sigmas (deg, and arc-minutes when under
// a degree), a small drawn level — a circle with a crosshair, north up, the bubble offset toward the
// azimuth the axis' top end leans to, one degree at the rim — and whether the heading was levelled with it.
// Absent (hidden) for a stream without accelerometers. QPainter only, so it works offscreen.
#include "core/stream/heading_estimate.h"

#include <QPointF>
#include <QWidget>

namespace northseek::widgets {

class BubbleLevel : public QWidget {
    Q_OBJECT
public:
    // The tilt at the rim of the drawn level; a larger one sits on the rim, drawn in the warning colour.
    static constexpr double kFullScaleDeg = 1.0;

    explicit BubbleLevel(QWidget* parent = nullptr);

    // The estimate's tilt: shown when the tilt is valid or failed with a reason (accelerometers present),
    // hidden when the estimate has no tilt at all (a single-axis stream).
    void setTilt(const TiltEstimate& tilt);
    void clear(); // hidden, nothing shown

    bool hasTilt() const { return tilt_.valid; }
    const TiltEstimate& tilt() const { return tilt_; }
    // Where the bubble's centre is drawn, in units of the level's radius: (east, north), length
    // min(tilt / kFullScaleDeg, 1) toward the azimuth; (0, 0) when the lean has no direction (within noise).
    QPointF bubbleOffset() const;

    // The lines as shown, numbers in the UI locale: "Tilt 0.5000° ± 0.0002°", "30.00′ ± 0.01′" (under a
    // degree; "" above), "toward 30.1° ± 0.2°", "Levelled: heading moved −0.441°"; or the reason there is
    // no tilt.
    QString magnitudeText() const;
    QString arcMinutesText() const;
    QString azimuthText() const;
    QString stateText() const;
    bool isLevelled() const { return tilt_.valid && tilt_.applied; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void updateTexts();
    TiltEstimate tilt_;
    bool shown_ = false; // a tilt (or its failure) to show
};

} // namespace northseek::widgets
