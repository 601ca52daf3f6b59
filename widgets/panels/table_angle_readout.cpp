#include "widgets/panels/table_angle_readout.h"

#include <QLocale>

#include <cmath>

namespace northseek::widgets {

TableAngleReadout::TableAngleReadout(QWidget* parent) : QLabel(parent) {
    setContentsMargins(6, 0, 6, 0);
    hide();
}

void TableAngleReadout::showStatus(const QString& source, double measuredShare, double fittedShare,
                                   qint64 readings, double latencyS) {
    const QLocale loc;
    commanded_ = source != QLatin1String("measured");
    const QString latency = std::isfinite(latencyS)
                                ? tr("clock latency %1 ms").arg(loc.toString(latencyS * 1e3, 'f', 2))
                                : tr("clock latency –");
    // A commanded angle is the one to notice: the heading of a one-direction carousel is then biased by the
    // table's ramps and speed error (METHOD.md section 3.5).
    setText(commanded_ ? tr("table angle: commanded · %1").arg(latency)
                       : tr("table angle: measured %1 % · %2")
                             .arg(loc.toString(100.0 * measuredShare, 'f', 0), latency));
    setStyleSheet(commanded_ ? QStringLiteral("color: #c0392b; font-weight: bold;") : QString());
    setToolTip(tr("Rotating samples whose table angle came from the turntable's position replies: %1 % "
                  "(fitted through the replies around them: %2 %), %3 replies placed on the gyro clock. "
                  "The clock model's latency is how far behind the freshest arrivals a gyro sample typically "
                  "reaches the computer.")
                   .arg(loc.toString(100.0 * measuredShare, 'f', 1),
                        loc.toString(100.0 * fittedShare, 'f', 1), loc.toString(readings)));
    show();
}

void TableAngleReadout::clearStatus() {
    commanded_ = false;
    clear();
    setToolTip(QString());
    hide();
}

} // namespace northseek::widgets
