#pragma once
// Heading convergence: the live estimate +- 1 sigma (band) against elapsed time on top, and below, on a log
// axis, the estimator's sigma against the planner's predicted sigma and the target. The heading is unwrapped
// so an estimate near north does not jump between 359 and 1 deg.
#include "core/stream/heading_estimate.h"
#include "widgets/plots/plot_widget.h"

#include <memory>
#include <vector>

namespace northseek::widgets {

class HeadingConvergencePlot : public PlotWidget {
    Q_OBJECT
public:
    explicit HeadingConvergencePlot(QWidget* parent = nullptr);
    ~HeadingConvergencePlot() override;

    // Invalid estimates are ignored. Elapsed times must not decrease (older ones are dropped).
    void appendEstimate(double elapsedS, const HeadingEstimate& estimate);
    void setPredictedSigma(const std::vector<double>& elapsedS, const std::vector<double>& sigmaDeg);
    void setTargetSigma(double sigmaDeg);   // <= 0: none
    void setTrueHeading(double headingDeg); // NaN: none (simulated runs know the truth)
    void clear() override;

    int estimateCount() const;
    // Last plotted heading (unwrapped, deg) and sigma; NaN when none.
    double lastHeadingDeg() const;
    double lastSigmaDeg() const;

protected:
    void applyColors(const PlotColors& colors) override;
    void retranslate() override;
    void prepareData(int widthPx) override; // time ticks spaced for the width

private:
    void rebuild();
    struct Impl;
    std::unique_ptr<Impl> d_;
};

} // namespace northseek::widgets
