#pragma once
// The status bar's word on a rotation's table angle (issue #16 item 6): measured (the turntable's position
// replies, placed on the gyro clock) or commanded (modelled from the rate: a bench that sends no replies,
// biased by its ramps and speed error), the share of samples with a measured angle, and the clock model's
// latency. Hidden for plans that do not rotate.
#include <QLabel>

namespace northseek::widgets {

class TableAngleReadout : public QLabel {
    Q_OBJECT
public:
    explicit TableAngleReadout(QWidget* parent = nullptr);
    // source "measured" | "commanded"; shares 0..1 of the rotating samples so far; latencyS host seconds
    // (NaN: the clock model is not ready yet).
    void showStatus(const QString& source, double measuredShare, double fittedShare, qint64 readings,
                    double latencyS);
    void clearStatus(); // hidden: no rotation
    bool isCommanded() const { return commanded_; }

private:
    bool commanded_ = false;
};

} // namespace northseek::widgets
