// The status bar's table-angle readout (issue #16 item 6): measured share and clock latency for a rotation,
// a commanded angle flagged, nothing for a plan that does not rotate.
#include "widgets/panels/table_angle_readout.h"

#include <QApplication>
#include <QtTest>

#include <cmath>

using northseek::widgets::TableAngleReadout;

class TstTableAngleReadout : public QObject {
    Q_OBJECT
private slots:
    void measuredShowsShareAndLatency() {
        QLocale::setDefault(QLocale::c());
        TableAngleReadout r;
        QVERIFY(r.isHidden()); // nothing until a rotation says where its angles come from
        r.showStatus(QStringLiteral("measured"), 0.987, 0.95, 4321, 4.2e-5);
        QVERIFY(!r.isHidden());
        QVERIFY(!r.isCommanded());
        QCOMPARE(r.text(), QStringLiteral("table angle: measured 99 % · clock latency 0.04 ms"));
        QVERIFY(r.toolTip().contains(QStringLiteral("98.7 %")));
        QVERIFY(r.toolTip().contains(QStringLiteral("95.0 %")));
        QVERIFY(r.toolTip().contains(QStringLiteral("4321 replies")));
        r.showStatus(QStringLiteral("measured"), 0.5, 0.0, 0, std::nan(""));
        QCOMPARE(r.text(), QStringLiteral("table angle: measured 50 % · clock latency –"));
    }

    void commandedIsFlaggedAndClearHides() {
        QLocale::setDefault(QLocale::c());
        TableAngleReadout r;
        r.showStatus(QStringLiteral("commanded"), 0.1, 0.0, 0, 1e-3);
        QVERIFY(r.isCommanded());
        QCOMPARE(r.text(), QStringLiteral("table angle: commanded · clock latency 1.00 ms"));
        QVERIFY(r.styleSheet().contains(QStringLiteral("color")));
        r.showStatus(QStringLiteral("measured"), 1.0, 1.0, 10, 1e-3);
        QVERIFY(!r.isCommanded());
        QVERIFY(r.styleSheet().isEmpty());
        r.clearStatus();
        QVERIFY(r.isHidden());
        QVERIFY(r.text().isEmpty());
    }
};

QTEST_MAIN(TstTableAngleReadout)
#include "tst_table_angle_readout.moc"
