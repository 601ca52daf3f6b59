// Long Monte Carlo (label soak, `make soak`): the paper's experiment in simulation beside its Table 3,
// coverage with the simulated sensor's bias instability, and the planner's predictions against Monte Carlo.
#include "core/math/filter/heading_kalman.h"
#include "core/math/noise/gyro_model.h"
#include "core/math/northfinding/estimators.h"
#include "core/math/northfinding/planner.h"
#include "tests/math/northfinding/sim_helpers.h"

#include <QtTest>

#include <cmath>

using namespace northseek;
using namespace northseek::northfinding;
using namespace nstest;

namespace {
constexpr double kLat = 29.5;

struct Runs {
    double se2 = 0.0, sigma = 0.0;
    int hits = 0, n = 0;
    void add(const HeadingEstimate& e, double truth) {
        const double err = headingError(e.heading_deg, truth);
        se2 += err * err;
        sigma += e.sigma_deg;
        hits += covers(e, truth);
        ++n;
    }
    double rms() const { return std::sqrt(se2 / n); }
    double meanSigma() const { return sigma / n; }
    double coverage() const { return double(hits) / n; }
};

HeadingEstimate kalmanOn(const std::vector<Sample>& samples, const NoiseModel& nm, double tau0) {
    filter::HeadingKalman::Options o;
    o.latitude_deg = kLat;
    o.noise = nm;
    o.sample_interval_s = tau0;
    filter::HeadingKalman kf(o);
    const auto mask = dwellMask(samples);
    for (size_t i = 0; i < samples.size(); ++i)
        if (mask[i])
            kf.update(samples[i]);
    return kf.current();
}
} // namespace

class TestNorthfindingSoak : public QObject {
    Q_OBJECT
private slots:
    void paperExperimentTable3() {
        // Liu et al. 2014: 36 positions at 10 deg, 29.5 N, SCC1300, about 2 h; Table 3 (truth -> computed):
        const double paperTruth[7] = {0, 30, 60, 90, 120, 150, 180};
        const double paperComputed[7] = {5.39, 23.88, 57.40, 91.57, 116.20, 156.11, 190.38};
        const auto spec = *sensorPreset("scc1300");
        const auto ang = sweepAngles(36, 1);
        qInfo("| truth | paper | paper err | fit | sigma | err | GLS (preset model) | sigma | err | KF | "
              "sigma | err |");
        qInfo("|---|---|---|---|---|---|---|---|---|---|---|---|");
        double paper2 = 0.0, fit2 = 0.0;
        for (int k = 0; k < 7; ++k) {
            const double h = paperTruth[k];
            noise::GyroModel g(spec, h, kLat, 2014 + k);
            auto rate = [&](double t, double th) { return g.rateAt(t, th, 0.0); };
            const auto samples = stepPlanSamples(ang, 5.0, 195.0, spec.rate_hz, rate);
            FitOptions o;
            o.latitude_deg = kLat;
            const auto fit = estimateFit(samples, o);
            o.noise = spec.noise;
            const auto gls = estimateFit(samples, o);
            const auto kf = kalmanOn(samples, spec.noise, 1.0 / spec.rate_hz);
            QVERIFY(fit.valid && gls.valid && kf.valid);
            const double pe = headingError(paperComputed[k], h);
            paper2 += pe * pe;
            fit2 += std::pow(headingError(fit.heading_deg, h), 2);
            qInfo("| %3.0f | %6.2f | %+5.2f | %6.2f | %.2f | %+5.2f | %6.2f | %.2f | %+5.2f | %6.2f | %.2f | "
                  "%+5.2f |",
                  h, paperComputed[k], pe, fit.heading_deg, fit.sigma_deg, headingError(fit.heading_deg, h),
                  gls.heading_deg, gls.sigma_deg, headingError(gls.heading_deg, h), kf.heading_deg,
                  kf.sigma_deg, headingError(kf.heading_deg, h));
            QVERIFY(std::fabs(headingError(fit.heading_deg, h)) < 3.5 * fit.sigma_deg);
            QVERIFY(std::fabs(headingError(gls.heading_deg, h)) < 3.5 * gls.sigma_deg);
        }
        qInfo("rms error: paper %.2f deg, fit %.2f deg", std::sqrt(paper2 / 7), std::sqrt(fit2 / 7));
    }

    void paperDesignMonteCarlo() {
        // The same design, 10 Hz output (same ARW), 36 headings x 10 seeds: rms and coverage of fit / GLS /
        // KF, and the planner's covariance-model prediction for this design.
        auto spec = *sensorPreset("scc1300");
        spec.rate_hz = 10.0;
        spec.lsb_dps = 0.0;
        const auto ang = sweepAngles(36, 1);
        Runs fit, gls, kf;
        for (int hi = 0; hi < 36; ++hi) {
            const double h = 10.0 * hi + 3.0;
            for (int r = 0; r < 10; ++r) {
                noise::GyroModel g(spec, h, kLat, 50000 + 100 * hi + r);
                auto rate = [&](double t, double th) { return g.rateAt(t, th, 0.0); };
                const auto samples = stepPlanSamples(ang, 5.0, 195.0, spec.rate_hz, rate);
                FitOptions o;
                o.latitude_deg = kLat;
                fit.add(estimateFit(samples, o), h);
                o.noise = spec.noise;
                gls.add(estimateFit(samples, o), h);
                kf.add(kalmanOn(samples, spec.noise, 1.0 / spec.rate_hz), h);
            }
        }
        SchemeParameters p{Scheme::NPosition, 36, 1, 5.0, 6.0};
        const double predicted = predictSigmaDeg(p, spec.noise, kLat, 7200.0);
        qInfo("36 x 1, 2 h, scc1300 (B = 1 deg/h), %d runs:", fit.n);
        qInfo("  fit (residual sigma): rms %.2f, mean sigma %.2f, coverage %.1f %%", fit.rms(),
              fit.meanSigma(), 100 * fit.coverage());
        qInfo("  GLS (noise model):    rms %.2f, mean sigma %.2f, coverage %.1f %%", gls.rms(),
              gls.meanSigma(), 100 * gls.coverage());
        qInfo("  KF (GM states):       rms %.2f, mean sigma %.2f, coverage %.1f %%", kf.rms(), kf.meanSigma(),
              100 * kf.coverage());
        qInfo("  planner (covariance model): %.2f deg", predicted);
        QVERIFY(gls.coverage() >= 0.92 && gls.coverage() <= 0.98);
        QVERIFY(kf.coverage() >= 0.92 && kf.coverage() <= 0.98);
        // Known limitation: without a noise model the residuals of one sweep cannot fully see 1/f noise at
        // the sweep frequency; the interval covers ~86 % (GLS/KF with the model: 95 %). Guard against
        // regressions.
        QVERIFY(fit.coverage() >= 0.84);
        QVERIFY(std::fabs(gls.rms() / predicted - 1.0) < 0.15);
    }

    void meanLevelLargeMonteCarlo() {
        // 36 headings x 200 runs at the dwell-mean level: rms within 3 % of the limit, coverage 94-96 %.
        const auto ang = sweepAngles(36, 2);
        const double aDegPerH = units::degPerSToDegPerH(units::horizontalEarthRateDegPerS(kLat));
        const double limit = units::radToDeg(0.45 * std::sqrt(2.0 / 2.0) / aDegPerH);
        noise::Random rng(99);
        Runs all;
        for (int hi = 0; hi < 36; ++hi)
            for (int r = 0; r < 200; ++r) {
                MeanSim s;
                s.heading_deg = 10.0 * hi;
                s.dwell_s = 100.0;
                FitOptions o;
                o.latitude_deg = kLat;
                all.add(estimateFit(simulateMeans(ang, s, rng), o), s.heading_deg);
            }
        qInfo("mean level, %d runs: rms %.3f (limit %.3f), coverage %.2f %%", all.n, all.rms(), limit,
              100 * all.coverage());
        QVERIFY(std::fabs(all.rms() / limit - 1.0) < 0.03);
        QVERIFY(all.coverage() >= 0.94 && all.coverage() <= 0.96);
    }

    void plannerAgainstMonteCarlo() {
        // Continuous rotation at 6 deg/s for 1 h with B = 1 deg/h, 10 Hz: PSD prediction vs Monte Carlo rms;
        // and 36 x 2 forward-then-back with the GLS fit.
        auto spec = *sensorPreset("scc1300");
        spec.rate_hz = 10.0;
        spec.lsb_dps = 0.0;
        Runs cont, npos;
        for (int hi = 0; hi < 24; ++hi) {
            const double h = 15.0 * hi;
            for (int r = 0; r < 8; ++r) {
                noise::GyroModel g(spec, h, kLat, 70000 + 10 * hi + r);
                auto rate = [&](double t, double th) { return g.rateAt(t, th, 6.0); };
                ContinuousOptions co;
                co.latitude_deg = kLat;
                cont.add(estimateContinuous(continuousSamples(6.0, 3600.0, spec.rate_hz, rate), co), h);
                noise::GyroModel g2(spec, h, kLat, 80000 + 10 * hi + r);
                auto rate2 = [&](double t, double th) { return g2.rateAt(t, th, 0.0); };
                FitOptions fo;
                fo.noise = spec.noise;
                npos.add(estimateFit(stepPlanSamples(sweepAngles(36, 2), 5.0, 45.0, spec.rate_hz, rate2), fo),
                         h);
            }
        }
        const double pc =
            predictSigmaDeg(SchemeParameters{Scheme::Continuous, 0, 0, 0.0, 6.0}, spec.noise, kLat, 3600.0);
        const double pn =
            predictSigmaDeg(SchemeParameters{Scheme::NPosition, 36, 2, 5.0, 6.0}, spec.noise, kLat, 3600.0);
        qInfo("continuous 1 h: MC rms %.3f (sigma %.3f, coverage %.1f %%), planner %.3f", cont.rms(),
              cont.meanSigma(), 100 * cont.coverage(), pc);
        qInfo("36 x 2, 1 h: MC rms %.3f (sigma %.3f, coverage %.1f %%), planner %.3f", npos.rms(),
              npos.meanSigma(), 100 * npos.coverage(), pn);
        QVERIFY(std::fabs(cont.rms() / pc - 1.0) < 0.15);
        QVERIFY(std::fabs(npos.rms() / pn - 1.0) < 0.15);
        QVERIFY(cont.coverage() >= 0.90);
    }
};

QTEST_GUILESS_MAIN(TestNorthfindingSoak)
#include "tst_northfinding_soak.moc"
