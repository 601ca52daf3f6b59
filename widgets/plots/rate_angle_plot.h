#pragma once
// Rate against table angle: per-position means with 95 % error bars against the fitted sinusoid
// w(theta) = A cos(psi + theta) + b (METHOD.md section 2), optionally the raw dwell samples (thinned to a
// bounded number), and a residual strip (mean minus model) below. A three-axis IMU's estimate (issue 17,
// METHOD.md section 3.10) adds the y gyro's means and its own sinusoid, 90 deg ahead of x's with the same
// (c, s) and y's bias, in a colour of its own.
#include "core/stream/heading_estimate.h"
#include "core/stream/sample.h"
#include "widgets/plots/plot_widget.h"
#include "widgets/plots/rate_time_plot.h" // RateUnit

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace northseek::widgets {

class RateAnglePlot : public PlotWidget {
    Q_OBJECT
public:
    static constexpr std::size_t maxRawPoints =
        20000; // raw scatter is thinned (every k-th sample) beyond this

    explicit RateAnglePlot(QWidget* parent = nullptr);
    ~RateAnglePlot() override;

    void setPositionMeans(const std::vector<PositionMean>& means);
    // The model curve: w = A cos(psi + theta) + b. Residuals are recomputed from it.
    void setFit(double headingDeg, double amplitudeDps, double biasDps);
    void clearFit();
    // Means and (when valid) the fit from an estimate.
    void setEstimate(const HeadingEstimate& estimate);

    // Raw points: dwell samples (and samples with unknown phase) with a finite table angle; others are
    // ignored.
    void appendRawSamples(const Sample* samples, std::size_t count);
    void appendRawSamples(const std::vector<Sample>& samples);
    void setRawPointsVisible(bool visible);
    bool rawPointsVisible() const { return rawVisible_; }
    std::size_t rawPointCount() const;

    void setRateUnit(RateUnit unit);
    void clear() override;

    std::size_t positionCount() const;
    bool hasFit() const { return hasFit_; }
    // Model value (deg/s) at a table angle; 0 without a fit.
    double modelDps(double tableDeg) const;
    // The horizontal gyro axes drawn: 1 (x), 2 once an estimate brings the y axis' part.
    int axisCount() const;
    std::size_t positionCount(int axis) const; // 0: x, 1: y
    // The y axis' model (deg/s): A cos(psi + theta + 90 deg) + b_y; 0 without a fit or a y axis.
    double modelYDps(double tableDeg) const;
    // The rate axis's range, in the unit shown: the means, their 95 % bars and the fit; raw samples (noise
    // ten times the signal for a MEMS gyro) are clipped to it rather than flattening the sinusoid, and set
    // it only while there are no means yet (their 2nd-98th percentiles).
    std::pair<double, double> rateAxisRange() const;

    QString residualAxisTitle() const; // as drawn at the last redraw
    QString meanAxisTitle() const;

protected:
    void applyColors(const PlotColors& colors) override;
    void retranslate() override;
    // The two y-axis titles stacked on the left must not run into each other: each is shortened to what
    // fits the height of its own axis rect.
    void prepareData(int widthPx) override;

private:
    void rebuild();
    struct Impl;
    std::unique_ptr<Impl> d_;
    RateUnit unit_ = RateUnit::DegPerHour;
    bool rawVisible_ = false;
    bool hasFit_ = false;
    double headingDeg_ = 0.0, amplitudeDps_ = 0.0, biasDps_ = 0.0;
    double yAzimuthDeg_ = 90.0, yBiasDps_ = 0.0;
};

} // namespace northseek::widgets
