// Soak (make soak): each preset's simulated static record, hours long, through the Allan engine's IEEE 952
// fit. The fit must return the preset's ARW and bias instability within its own confidence, over several
// seeds.
#include "core/math/allan/allan.h"
#include "core/math/allan/noise_fit.h"
#include "core/math/noise/gyro_model.h"
#include "core/math/noise/sensor_spec.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace northseek;

class TestNoiseSoak : public QObject {
    Q_OBJECT
private slots:
    void allanFitRecoversPresets_data();
    void allanFitRecoversPresets();
};

void TestNoiseSoak::allanFitRecoversPresets_data() {
    QTest::addColumn<QString>("preset");
    QTest::addColumn<double>("rateHz");
    QTest::addColumn<double>("hours");
    QTest::addColumn<int>("seeds");
    // At 10 Hz to keep the run short. The scc1300's ARW meets its floor near 1650 s, so 48 h. (Its 0.02 deg/s
    // LSB is dropped here: at 10 Hz it would add 6 % variance; the $GYR bridge sends averaged floats anyway,
    // and the LSB's closed form at 100 Hz is checked in tst_noise.)
    QTest::newRow("scc1300") << QStringLiteral("scc1300") << 10.0 << 48.0 << 3;
    QTest::newRow("adis16495") << QStringLiteral("adis16495") << 10.0 << 24.0 << 4;
    QTest::newRow("fog") << QStringLiteral("fog") << 10.0 << 24.0 << 4;
}

void TestNoiseSoak::allanFitRecoversPresets() {
    QFETCH(QString, preset);
    QFETCH(double, rateHz);
    QFETCH(double, hours);
    QFETCH(int, seeds);
    SensorSpec s = *sensorPreset(preset.toStdString());
    s.rate_hz = rateHz;
    s.lsb_dps = 0.0;
    const auto n = static_cast<std::size_t>(hours * 3600.0 * rateHz);
    int withinN = 0, withinB = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
        noise::GyroModel g(s, 0.0, 29.5, static_cast<std::uint64_t>(seed) * 1000003u);
        std::vector<double> y(n);
        for (std::size_t i = 0; i < n; ++i)
            y[i] = g.rateAt(static_cast<double>(i) / rateHz, 0.0, 0.0);
        const auto curve = allan::oadev(y, 1.0 / rateHz,
                                        allan::octaveGrid(allan::maxClusterSize(allan::Deviation::OADEV, n)));
        const auto fit = allan::fitNoiseModel(curve);
        QVERIFY2(fit.ok, fit.message.c_str());
        const double N = fit.model.arw_deg_per_sqrt_h, Ns = fit.sigma.arw_deg_per_sqrt_h;
        const double B = fit.model.bias_instability_deg_per_h, Bs = fit.sigma.bias_instability_deg_per_h;
        qInfo("%s seed %d: N %.5f +- %.5f (%.5f)  B %.4f +- %.4f (%.4f) deg/h", qPrintable(preset), seed, N,
              Ns, s.noise.arw_deg_per_sqrt_h, B, Bs, s.noise.bias_instability_deg_per_h);
        withinN += std::fabs(N - s.noise.arw_deg_per_sqrt_h) <= 3.0 * Ns ? 1 : 0;
        withinB += std::fabs(B - s.noise.bias_instability_deg_per_h) <= 3.0 * Bs ? 1 : 0;
        QVERIFY(std::fabs(N / s.noise.arw_deg_per_sqrt_h - 1.0) < 0.05);
        QVERIFY(std::fabs(B / s.noise.bias_instability_deg_per_h - 1.0) < 0.25);
    }
    QCOMPARE(withinN, seeds);
    QVERIFY(withinB >= seeds - 1);
}

QTEST_GUILESS_MAIN(TestNoiseSoak)
#include "tst_noise_soak.moc"
