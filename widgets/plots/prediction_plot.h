#pragma once
// The planner's predicted heading sigma against total time for the chosen plan (log axis), with the target
// and the plan's end marked: how long a plan must run for a given accuracy, before running it.
#include "widgets/plots/plot_widget.h"

#include <memory>
#include <vector>

namespace northseek::widgets {

class PredictionPlot : public PlotWidget {
    Q_OBJECT
public:
    explicit PredictionPlot(QWidget* parent = nullptr);
    ~PredictionPlot() override;

    void setPrediction(const std::vector<double>& timeS, const std::vector<double>& sigmaDeg);
    void setTarget(double sigmaDeg); // <= 0: none
    void setPlanEnd(double timeS);   // <= 0: none
    void clear() override;
    int pointCount() const;

    QSize sizeHint() const override { return {320, 200}; }
    QSize minimumSizeHint() const override { return {220, 150}; }

protected:
    void applyColors(const PlotColors& colors) override;
    void retranslate() override;

private:
    void rebuild();
    struct Impl;
    std::unique_ptr<Impl> d_;
};

} // namespace northseek::widgets
