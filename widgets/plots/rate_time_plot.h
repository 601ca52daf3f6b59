#pragma once
// Rate against time: the raw gyro rate with the table angle on a second axis, and under it a strip with the
// filtered rate (the paper's filter) on its own autoscaled axis and the sensor temperature; the move / settle
// / dwell phases shaded in both. Built for hours at 1 kHz: samples go into a min/max pyramid and every redraw
// draws at most two points per pixel column of the visible range; wheel zoom and drag (time axis)
// re-decimate. The rate axis follows the visible data. Double-click: show everything again. A three-axis
// IMU's y and z gyros (issue 17) are traces of their own on the same axes, raw above and filtered in the
// strip, kept in a second pyramid that exists only once a sample carries them.
#include "core/stream/sample.h"
#include "widgets/plots/plot_widget.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace northseek::widgets {

enum class RateUnit { DegPerSecond, DegPerHour };

class RateTimePlot : public PlotWidget {
    Q_OBJECT
public:
    explicit RateTimePlot(QWidget* parent = nullptr);
    ~RateTimePlot() override;

    // Appends a batch in stream order (times must not decrease; older samples are dropped). `filteredDps`,
    // when given, holds the filtered rate of each sample (same count; NaN where there is none);
    // `filteredYDps` / `filteredZDps` the same for a three-axis IMU's y and z gyros.
    void appendSamples(const Sample* samples, std::size_t count, const double* filteredDps = nullptr,
                       const double* filteredYDps = nullptr, const double* filteredZDps = nullptr);
    void appendSamples(const std::vector<Sample>& samples, const std::vector<double>& filteredDps = {});
    void clear() override;

    void setRateUnit(RateUnit unit);
    RateUnit rateUnit() const { return unit_; }
    void setRawVisible(bool visible);
    void setFilteredVisible(bool visible);
    void setTableAngleVisible(bool visible);
    void setPhasesVisible(bool visible);

    // Following: the time axis spans all data and grows with it (the default). Zoom or pan stops following;
    // showAll() (or a double-click) resumes it.
    void showAll();
    void setVisibleTimeRange(double t0S, double t1S);
    bool isFollowing() const { return following_; }

    std::size_t sampleCount() const;
    double firstTimeS() const;
    double lastTimeS() const;
    // Points handed to QCustomPlot by the last decimation (all traces): bounded by the width, not the data.
    std::size_t drawnPointCount() const { return drawnPoints_; }
    // Current axis ranges (after the last redraw), in the axis units (s, rate unit, deg).
    void timeRange(double& lo, double& hi) const;
    void rateRange(double& lo, double& hi) const;
    // The filtered rate's own axis (the strip under the raw rate), in the rate unit; and whether the strip's
    // temperature trace is drawn (samples with a temperature).
    void filteredRange(double& lo, double& hi) const;
    bool temperatureShown() const;
    // The gyro axes with a trace: 1 (x, the single-axis rate) up to 3 (x, y, z of an IMU); and the points
    // the last redraw drew for axis 0..2's raw and filtered traces.
    int axisCount() const;
    std::size_t drawnAxisPoints(int axis, bool filtered) const;

protected:
    void prepareData(int widthPx) override;
    void applyColors(const PlotColors& colors) override;
    void retranslate() override;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
    RateUnit unit_ = RateUnit::DegPerHour;
    bool following_ = true;
    std::size_t drawnPoints_ = 0;
};

} // namespace northseek::widgets
