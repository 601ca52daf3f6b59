// A three-axis IMU on the table, drawn (issue 17 item 6 and the GUI part of item 5): the rate plot's y and
// z traces, the rate-vs-angle plot's y means on their own sinusoid, the bubble level's tilt, the plan
// panel's axis count. The stream is built from the closed forms of METHOD.md sections 3.10 and 3.11 and
// goes through the live-view model and the one analysis path, as the window's does.
#include "core/analysis/analysis.h"
#include "core/live/live_view.h"
#include "core/math/noise_model.h"
#include "core/math/units.h"
#include "widgets/compass/bubble_level.h"
#include "widgets/panels/plan_panel.h"
#include "widgets/plots/rate_angle_plot.h"
#include "widgets/plots/rate_time_plot.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace northseek;
using namespace northseek::widgets;

namespace {
constexpr double kLat = 60.0, kHeading = 40.0, kTiltDeg = 0.5, kTiltAzimuthDeg = 30.0;
constexpr double kBiasY = 2e-4;     // deg/s
constexpr double kTableRate = 10.0; // deg/s while the table moves: the z gyro sees it

// Four positions of 120 s at 50 Hz with 9 s moves: x = A cos(psi + theta) + b_x, y = -A sin(psi + theta)
// + b_y, z = -omega sin(lat) (plus the table's own rate while it turns); the accelerometers of a table
// axis leaning kTiltDeg toward kTiltAzimuthDeg: f_x = -u cos(theta) - v sin(theta), f_y = u sin(theta) -
// v cos(theta), (u, v) = sin(beta) (cos phi, sin phi), phi = alpha - psi; f_z = -cos(beta).
std::vector<Sample> imuRun(unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gyro(0.0, 0.002), acc(0.0, 1e-4);
    const double a = units::horizontalEarthRateDegPerS(kLat);
    const double vertical = -units::earthRateDegPerS * std::sin(units::degToRad(kLat));
    const double beta = units::degToRad(kTiltDeg), phi = units::degToRad(kTiltAzimuthDeg - kHeading);
    const double u = std::sin(beta) * std::cos(phi), v = std::sin(beta) * std::sin(phi);
    const double hz = 50.0;
    std::vector<Sample> out;
    double t = 0.0;
    std::uint64_t seq = 0;
    for (int k = 0; k < 4; ++k) {
        const double theta = 90.0 * k;
        const auto push = [&](double tableDeg, Phase phase, double tableRate) {
            Sample s;
            s.t_s = t;
            s.table_deg = tableDeg;
            const double th = units::degToRad(tableDeg), ps = units::degToRad(kHeading + tableDeg);
            s.rate_dps = a * std::cos(ps) + 1e-4 + gyro(rng);
            s.rate_y_dps = static_cast<float>(-a * std::sin(ps) + kBiasY + gyro(rng));
            s.rate_z_dps = static_cast<float>(vertical + tableRate + gyro(rng));
            s.acc_x_g = static_cast<float>(-u * std::cos(th) - v * std::sin(th) + acc(rng));
            s.acc_y_g = static_cast<float>(u * std::sin(th) - v * std::cos(th) + acc(rng));
            s.acc_z_g = static_cast<float>(-std::cos(beta) + acc(rng));
            s.phase = phase;
            s.position = k;
            s.seq = seq++;
            out.push_back(s);
            t += 1.0 / hz;
        };
        if (k > 0)
            for (int i = 0; i < static_cast<int>(9.0 * hz); ++i)
                push(theta - 90.0 + kTableRate * (i / hz), Phase::Move, kTableRate);
        for (int i = 0; i < static_cast<int>(120.0 * hz); ++i)
            push(theta, i < hz ? Phase::Settle : Phase::Dwell, 0.0);
    }
    return out;
}

HeadingEstimate analyzeRun(const std::vector<Sample>& run) {
    analysis::AnalysisOptions o;
    o.method = analysis::Method::Fit;
    o.latitude_deg = kLat;
    return analysis::analyze(run, o).first();
}
} // namespace

class TestImuViews : public QObject {
    Q_OBJECT
private slots:
    // Every gyro axis has its traces, raw and filtered (the filter run by LiveView), and the rate axis holds
    // x, y and z's -omega sin(lat) but not the table's 10 deg/s on z while it moves.
    void rateTimePlotDrawsEveryAxis() {
        const std::vector<Sample> run = imuRun(1);
        live::LiveView model;
        RateTimePlot plot;
        plot.resize(900, 420);
        QObject::connect(&model, &live::LiveView::samplesAdded, &plot,
                         [&](const QVector<Sample>& batch, const std::vector<double>& filtered) {
                             QCOMPARE(model.lastFilteredY().size(), filtered.size());
                             plot.appendSamples(batch.constData(), static_cast<std::size_t>(batch.size()),
                                                filtered.data(), model.lastFilteredY().data(),
                                                model.lastFilteredZ().data());
                         });
        for (std::size_t i = 0; i < run.size(); i += 1000)
            model.addSamples(
                QVector<Sample>(run.begin() + static_cast<std::ptrdiff_t>(i),
                                run.begin() + static_cast<std::ptrdiff_t>(std::min(run.size(), i + 1000))));
        // The last batch ends in the 270 deg dwell: the filter has settled on each axis' level there.
        const double a = units::horizontalEarthRateDegPerS(kLat), ps = units::degToRad(kHeading + 270.0);
        const double vertical = -units::earthRateDegPerS * std::sin(units::degToRad(kLat));
        QVERIFY2(std::fabs(model.lastFilteredY().back() - (-a * std::sin(ps) + kBiasY)) < 0.1 * a,
                 qPrintable(QString::number(model.lastFilteredY().back())));
        QVERIFY2(std::fabs(model.lastFilteredZ().back() - vertical) < 0.1 * a,
                 qPrintable(QString::number(model.lastFilteredZ().back())));
        QVERIFY(std::fabs(model.lastFiltered().back() - (a * std::cos(ps) + 1e-4)) < 0.1 * a);
        plot.replotNow();
        QCOMPARE(plot.axisCount(), 3);
        for (int axis = 0; axis < 3; ++axis) {
            QVERIFY2(plot.drawnAxisPoints(axis, false) > 100, qPrintable(QString::number(axis)));
            QVERIFY2(plot.drawnAxisPoints(axis, true) > 100, qPrintable(QString::number(axis)));
        }
        double r0 = 0, r1 = 0, f0 = 0, f1 = 0;
        plot.rateRange(r0, r1);
        plot.filteredRange(f0, f1);
        const double zLevel = -units::earthRateDegPerS * std::sin(units::degToRad(kLat)) * 3600.0; // -13
        QVERIFY2(r0 < zLevel && r1 < 1000.0, qPrintable(QStringLiteral("%1 %2").arg(r0).arg(r1)));
        QVERIFY2(f0 < zLevel && f1 > 0.5 * units::horizontalEarthRateDegPerS(kLat) * 3600.0 && f1 < 100.0,
                 qPrintable(QStringLiteral("%1 %2").arg(f0).arg(f1)));

        // A single-axis stream has one axis and no IMU pyramid.
        std::vector<Sample> single = run;
        for (Sample& s : single)
            s.rate_y_dps = s.rate_z_dps = std::numeric_limits<float>::quiet_NaN();
        plot.clear();
        plot.appendSamples(single);
        plot.replotNow();
        QCOMPARE(plot.axisCount(), 1);
        QCOMPARE(plot.drawnAxisPoints(1, false), std::size_t(0));
        QVERIFY(plot.drawnAxisPoints(0, false) > 100);
    }

    // The y means lie on y's own sinusoid (90 deg ahead of x's, y's bias), within their noise, and the x
    // curve follows the fit's (c, s), not the levelled heading that the tilt moved off it.
    void rateAnglePlotDrawsTheYAxisOnItsSinusoid() {
        const HeadingEstimate e = analyzeRun(imuRun(2));
        QVERIFY2(e.valid, e.error.c_str());
        QCOMPARE(e.axis_estimates.size(), std::size_t(2));
        QVERIFY(e.tilt.applied && std::fabs(e.tilt.heading_correction_deg) > 0.1);
        RateAnglePlot plot;
        plot.setEstimate(e);
        QCOMPARE(plot.axisCount(), 2);
        QCOMPARE(plot.positionCount(1), std::size_t(4));
        const double a = units::horizontalEarthRateDegPerS(kLat);
        for (const PositionMean& m : e.axis_estimates[1].positions) {
            QVERIFY2(std::fabs(plot.modelYDps(m.table_deg) - m.mean_rate_dps) < 5.0 * m.sem_dps + 1e-6,
                     qPrintable(QString::number(m.table_deg)));
            // y's model is x's a quarter turn on, with its own bias.
            const double shifted = plot.modelDps(m.table_deg + 90.0) - e.axis_estimates[0].bias_dps +
                                   e.axis_estimates[1].bias_dps;
            QVERIFY(std::fabs(plot.modelYDps(m.table_deg) - shifted) < 1e-12);
            QVERIFY(std::fabs(plot.modelYDps(m.table_deg) -
                              (-a * std::sin(units::degToRad(kHeading + m.table_deg)) + kBiasY)) < 0.05 * a);
        }
        for (const PositionMean& m : e.positions)
            QVERIFY2(std::fabs(plot.modelDps(m.table_deg) - m.mean_rate_dps) < 5.0 * m.sem_dps + 1e-6,
                     qPrintable(QString::number(m.table_deg)));
        // A single-axis estimate has the x axis only.
        HeadingEstimate single = e;
        single.axis_estimates.clear();
        plot.setEstimate(single);
        QCOMPARE(plot.axisCount(), 1);
        QCOMPARE(plot.positionCount(1), std::size_t(0));
    }

    // The level shows the known tilt within its sigma, the bubble toward its azimuth, and is absent for an
    // estimate without accelerometers.
    void bubbleLevelShowsTheTilt() {
        const HeadingEstimate e = analyzeRun(imuRun(3));
        QVERIFY2(e.valid && e.tilt.valid, e.tilt.error.c_str());
        QVERIFY2(std::fabs(e.tilt.deg - kTiltDeg) < 4.0 * e.tilt.sigma_deg + 1e-4,
                 qPrintable(QStringLiteral("%1 +- %2").arg(e.tilt.deg).arg(e.tilt.sigma_deg)));
        BubbleLevel level;
        level.setTilt(e.tilt);
        QVERIFY(!level.isHidden());
        QVERIFY(level.isLevelled());
        const QPointF o = level.bubbleOffset();
        QVERIFY2(std::fabs(std::hypot(o.x(), o.y()) - kTiltDeg / BubbleLevel::kFullScaleDeg) < 0.01,
                 qPrintable(QStringLiteral("%1 %2").arg(o.x()).arg(o.y())));
        const double az = units::radToDeg(std::atan2(o.x(), o.y()));
        QVERIFY2(std::fabs(az - kTiltAzimuthDeg) < 4.0 * e.tilt.azimuth_sigma_deg + 0.5,
                 qPrintable(QString::number(az)));
        const QString mag = level.magnitudeText(), minutes = level.arcMinutesText();
        QVERIFY2(mag.startsWith(QStringLiteral("Tilt 0.5")) || mag.startsWith(QStringLiteral("Tilt 0.4")),
                 qPrintable(mag));
        QVERIFY2(minutes.startsWith(QStringLiteral("30.0")) || minutes.startsWith(QStringLiteral("29.9")),
                 qPrintable(minutes));
        QVERIFY2(level.azimuthText().startsWith(QStringLiteral("toward 30")) ||
                     level.azimuthText().startsWith(QStringLiteral("toward 29")),
                 qPrintable(level.azimuthText()));
        QVERIFY2(level.stateText().startsWith(QStringLiteral("Levelled")), qPrintable(level.stateText()));
        // The bubble is drawn up and to the right of the crosshair (north-east).
        level.resize(300, level.sizeHint().height());
        const QImage img = level.grab().toImage();
        const QColor bubble(40, 160, 70);
        double sx = 0, sy = 0;
        int n = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.height(); ++x) {
                const QColor c = img.pixelColor(x, y);
                if (std::abs(c.red() - bubble.red()) < 40 && std::abs(c.green() - bubble.green()) < 40 &&
                    std::abs(c.blue() - bubble.blue()) < 40)
                    sx += x, sy += y, ++n;
            }
        QVERIFY(n > 10);
        QVERIFY2(sx / n > img.height() / 2.0 && sy / n < img.height() / 2.0,
                 qPrintable(QStringLiteral("%1 %2 of %3").arg(sx / n).arg(sy / n).arg(img.height())));
        // --level off: the same tilt, "not levelled".
        TiltEstimate off = e.tilt;
        off.applied = false;
        level.setTilt(off);
        QVERIFY(!level.isLevelled());
        QVERIFY2(level.stateText().startsWith(QStringLiteral("Not levelled")), qPrintable(level.stateText()));
        // No accelerometers: no level.
        std::vector<Sample> gyrosOnly = imuRun(3);
        for (Sample& s : gyrosOnly)
            s.acc_x_g = s.acc_y_g = s.acc_z_g = std::numeric_limits<float>::quiet_NaN();
        level.setTilt(analyzeRun(gyrosOnly).tilt);
        QVERIFY(level.isHidden());
    }

    // The plan panel's prediction says the axes it assumes: both for a four-position plan with an IMU,
    // sigma / sqrt(2) of one axis with equal noise.
    void planPanelSaysTheAxisCount() {
        PlanPanel panel;
        QString err;
        QVERIFY2(panel.loadPlanFile(QStringLiteral("four-position"), &err), qPrintable(err));
        NoiseModel white; // white noise alone: the closed form, sigma = ARW sqrt(2 / T) / A per axis
        white.arw_deg_per_sqrt_h = 0.45;
        panel.setNoiseModel(white, QStringLiteral("white"));
        panel.setGyroAxes(1);
        const double one = panel.predictedSigmaAtEndDeg();
        QCOMPARE(panel.predictionAxes(), 1);
        QVERIFY2(panel.summaryText().contains(QStringLiteral("one gyro axis")),
                 qPrintable(panel.summaryText()));
        panel.setGyroAxes(2);
        QCOMPARE(panel.predictionAxes(), 2);
        QVERIFY2(panel.summaryText().contains(QStringLiteral("2 horizontal gyro axes")),
                 qPrintable(panel.summaryText()));
        QVERIFY2(std::fabs(panel.predictedSigmaAtEndDeg() - one / std::sqrt(2.0)) < 0.02 * one,
                 qPrintable(QStringLiteral("%1 %2").arg(panel.predictedSigmaAtEndDeg()).arg(one)));
    }
};

QTEST_MAIN(TestImuViews)
#include "tst_imu_views.moc"
