// The paper's 2-state rate filter (closed-form Riccati checks) and the heading Kalman filter + RTS smoother
// (agreement with the batch fit, honest variance, smoothed bias).
#include "core/math/filter/heading_kalman.h"
#include "core/math/filter/paper_rate_filter.h"
#include "core/math/noise/gyro_model.h"
#include "core/math/northfinding/estimators.h"
#include "tests/math/northfinding/sim_helpers.h"

#include <QtTest>

#include <cmath>
#include <cstdint>

using namespace northseek;
using namespace northseek::filter;
using namespace nstest;

namespace {
constexpr double kLat = 29.5;

NoiseModel whiteModel(double arw) {
    NoiseModel m;
    m.arw_deg_per_sqrt_h = arw;
    return m;
}
} // namespace

class TestFilter : public QObject {
    Q_OBJECT
private slots:
    // ---------------- paper filter ----------------
    void paperFilterFirstStepUsesPreviousPosterior() {
        // P_0 = I, A = [[1,0],[1,0]]: P_{1|0} = A P_0 A^T + B Q B^T = [[1+q, 1], [1, 1]], K = (1+q) /
        // (1+q+r).
        PaperRateFilter::Options o;
        o.process_variance = 0.1;
        o.measurement_variance = 0.5;
        PaperRateFilter f(o);
        const double y = f.update(2.0);
        QVERIFY(std::fabs(f.gain() - 1.1 / 1.6) < 1e-15);
        QVERIFY(std::fabs(y - 2.0 * 1.1 / 1.6) < 1e-15);
        // Second step from P_{1|1}, not from P_{1|0} (the printed eq. 6 would reuse P_{1|0}).
        const double p11 = (1.0 - 1.1 / 1.6) * 1.1;
        f.update(2.0);
        QVERIFY(std::fabs(f.gain() - (p11 + 0.1) / (p11 + 0.1 + 0.5)) < 1e-15);
    }
    void paperFilterSteadyStateGain() {
        // Random walk + white noise: steady P_pred = (q + sqrt(q^2 + 4 q r)) / 2, K = P_pred / (P_pred + r).
        PaperRateFilter::Options o;
        o.process_variance = 1e-8;
        o.measurement_variance = 3.6e-3;
        PaperRateFilter f(o);
        for (int i = 0; i < 200000; ++i)
            f.update(0.0);
        const double q = o.process_variance, r = o.measurement_variance;
        const double pp = 0.5 * (q + std::sqrt(q * q + 4 * q * r));
        QVERIFY2(std::fabs(f.gain() / (pp / (pp + r)) - 1.0) < 1e-6, qPrintable(QString::number(f.gain())));
    }
    void paperFilterSteadyPathIsTheFullAlgebra() {
        // Once P stops moving, update() skips the covariance algebra (a 7-hour replay's filtered rate): every
        // output and gain stays bit for bit what the full step gives, on data and with the defaults.
        PaperRateFilter::Options o;
        o.initial_rate_dps = 0.3;
        PaperRateFilter f(o);
        Eigen::Vector2d x = Eigen::Vector2d::Constant(o.initial_rate_dps);
        Eigen::Matrix2d p = Eigen::Matrix2d::Identity();
        std::uint64_t state = 20;
        int same = 0;
        for (int i = 0; i < 400000; ++i) {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            const double rate = 0.3 + 0.06 * (static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5);
            const Eigen::Vector2d xp = o.a * x;
            Eigen::Matrix2d pp = o.a * p * o.a.transpose();
            pp(0, 0) += o.process_variance;
            const Eigen::Vector2d k = pp.col(0) / (pp(0, 0) + o.measurement_variance);
            x = xp + k * (rate - xp(0));
            p = pp - k * pp.row(0);
            const double y = f.update(rate);
            same += y == x(0) && f.gain() == k(0);
        }
        QCOMPARE(same, 400000);
        QVERIFY(f.covariance() == p);
    }
    void paperFilterSmoothsWhiteNoise() {
        // At steady state it is an exponential smoother: var(out) / var(in) = K / (2 - K) on white input.
        PaperRateFilter::Options o;
        o.process_variance = 1e-7;
        o.measurement_variance = 1e-2;
        PaperRateFilter f(o);
        noise::Random rng(1);
        for (int i = 0; i < 20000; ++i)
            f.update(0.1 * rng.gaussian());
        const double k = f.gain();
        double s2 = 0.0;
        const int n = 400000;
        for (int i = 0; i < n; ++i) {
            const double y = f.update(0.1 * rng.gaussian());
            s2 += y * y;
        }
        const double ratio = s2 / n / 1e-2;
        qInfo("paper filter: K %.4g, variance ratio %.4g (expected %.4g)", k, ratio, k / (2 - k));
        QVERIFY(std::fabs(ratio / (k / (2 - k)) - 1.0) < 0.1);
    }

    // ---------------- heading Kalman filter ----------------
    void kalmanNotObservableAtOneAngle() {
        HeadingKalman::Options o;
        o.latitude_deg = kLat;
        o.noise = whiteModel(0.45);
        o.sample_interval_s = 0.1;
        HeadingKalman kf(o);
        for (int i = 0; i < 100; ++i) {
            Sample s;
            s.t_s = 0.1 * i;
            s.table_deg = 0.0;
            s.rate_dps = 0.003;
            QVERIFY(kf.update(s));
        }
        QVERIFY(!kf.current().valid);
        Sample bad;
        bad.t_s = 11.0;
        bad.rate_dps = std::nan("");
        bad.table_deg = 0.0;
        QVERIFY(!kf.update(bad));
    }
    void kalmanAgreesWithBatchFit() {
        // White noise, constant bias: the KF with diffuse priors is the least-squares fit on the same
        // samples.
        const double a = units::horizontalEarthRateDegPerS(kLat);
        const double rateHz = 20.0;
        const double sigmaSample = units::degPerSqrtHToDegPerSqrtS(0.45) * std::sqrt(rateHz);
        const auto ang = sweepAngles(12, 2);
        noise::Random rng(7);
        for (double h : {0.0, 47.0, 135.0, 200.0, 290.0}) {
            auto rate = [&](double, double th) {
                return a * std::cos(units::degToRad(h + th)) + 0.02 + sigmaSample * rng.gaussian();
            };
            const auto samples = stepPlanSamples(ang, 5.0, 100.0, rateHz, rate);
            northfinding::FitOptions fo;
            fo.latitude_deg = kLat;
            fo.drift = northfinding::DriftModel::None;
            fo.noise = whiteModel(0.45);
            const auto fit = northfinding::estimateFit(samples, fo);
            HeadingKalman::Options o;
            o.latitude_deg = kLat;
            o.noise = whiteModel(0.45);
            o.sample_interval_s = 1.0 / rateHz;
            HeadingKalman kf(o);
            const auto mask = northfinding::dwellMask(samples);
            for (size_t i = 0; i < samples.size(); ++i)
                if (mask[i])
                    kf.update(samples[i]);
            const auto e = kf.current();
            QVERIFY2(e.valid, e.error.c_str());
            const double d = std::fabs(headingError(e.heading_deg, fit.heading_deg));
            qInfo("heading %5.1f: fit %.3f +- %.3f, KF %.3f +- %.3f", h, fit.heading_deg, fit.sigma_deg,
                  e.heading_deg, e.sigma_deg);
            QVERIFY(d < 0.02 * fit.sigma_deg);
            QVERIFY(std::fabs(e.sigma_deg / fit.sigma_deg - 1.0) < 0.02);
            // The smoother gives the same heading from block means.
            const auto sm = HeadingKalman::smooth(samples, o, 1.0, &mask);
            QVERIFY(std::fabs(headingError(sm.estimate.heading_deg, fit.heading_deg)) < 0.05 * fit.sigma_deg);
        }
    }
    void kalmanCoverageWithBiasInstability() {
        // Simulated sensor with bias instability (B = 1 deg/h, ARW 0.45), 10 Hz, 36 positions x 2 sweeps of
        // 50 s (1 h): the KF with Gauss-Markov states must give an honest interval, close to the GLS fit's.
        auto spec = *sensorPreset("scc1300");
        spec.rate_hz = 10.0;
        spec.lsb_dps = 0.0;
        const auto ang = sweepAngles(36, 2);
        int hits = 0, runs = 0, hitsFit = 0;
        double se2 = 0.0, ss = 0.0, dd = 0.0;
        for (int hi = 0; hi < 12; ++hi) {
            const double h = 30.0 * hi + 5.0;
            for (int r = 0; r < 10; ++r) {
                noise::GyroModel g(spec, h, kLat, 1000 + 17 * hi + r);
                auto rate = [&](double t, double th) { return g.rateAt(t, th, 0.0); };
                const auto samples = stepPlanSamples(ang, 5.0, 45.0, spec.rate_hz, rate);
                HeadingKalman::Options o;
                o.latitude_deg = kLat;
                o.noise = spec.noise;
                o.sample_interval_s = 1.0 / spec.rate_hz;
                HeadingKalman kf(o);
                const auto mask = northfinding::dwellMask(samples);
                for (size_t i = 0; i < samples.size(); ++i)
                    if (mask[i])
                        kf.update(samples[i]);
                const auto e = kf.current();
                QVERIFY(e.valid);
                northfinding::FitOptions fo;
                fo.latitude_deg = kLat;
                fo.noise = spec.noise;
                const auto fit = northfinding::estimateFit(samples, fo);
                const double err = headingError(e.heading_deg, h);
                se2 += err * err;
                ss += e.sigma_deg;
                dd += std::pow(headingError(e.heading_deg, fit.heading_deg) / fit.sigma_deg, 2);
                hits += covers(e, h);
                hitsFit += covers(fit, h);
                ++runs;
            }
        }
        const double rms = std::sqrt(se2 / runs);
        qInfo("KF with GM states: rms %.3f deg, mean sigma %.3f, coverage %.1f %% (GLS fit %.1f %%), rms(KF "
              "- fit) "
              "%.2f sigma, %d runs",
              rms, ss / runs, 100.0 * hits / runs, 100.0 * hitsFit / runs, std::sqrt(dd / runs), runs);
        QVERIFY(double(hits) / runs >= 0.90);
        QVERIFY(std::fabs(rms / (ss / runs) - 1.0) < 0.25);
        QVERIFY(std::sqrt(dd / runs) < 0.5);
    }
    void smootherTracksTheBias() {
        // A random-walk bias (K large enough to wander visibly) on a 4-position plan repeated: the RTS bias
        // trajectory must follow the truth within its own sigma most of the time.
        const double a = units::horizontalEarthRateDegPerS(kLat);
        NoiseModel nm;
        nm.arw_deg_per_sqrt_h = 0.45;
        nm.rrw_deg_per_h_per_sqrt_h = 20.0;
        const double k = units::degPerHPerSqrtHToDegPerSPerSqrtS(nm.rrw_deg_per_h_per_sqrt_h);
        const double rateHz = 10.0, sigmaSample = units::degPerSqrtHToDegPerSqrtS(0.45) * std::sqrt(rateHz);
        noise::Random rng(9);
        double bias = 0.0;
        std::vector<double> truthT, truthB;
        auto rate = [&](double t, double th) {
            bias += k * std::sqrt(1.0 / rateHz) * rng.gaussian();
            truthT.push_back(t);
            truthB.push_back(bias);
            return a * std::cos(units::degToRad(60.0 + th)) + bias + sigmaSample * rng.gaussian();
        };
        const auto samples = stepPlanSamples(sweepAngles(4, 8), 5.0, 60.0, rateHz, rate);
        HeadingKalman::Options o;
        o.latitude_deg = kLat;
        o.noise = nm;
        o.sample_interval_s = 1.0 / rateHz;
        const auto mask = northfinding::dwellMask(samples);
        const auto sm = HeadingKalman::smooth(samples, o, 2.0, &mask);
        QVERIFY(sm.estimate.valid);
        QVERIFY(sm.t_s.size() > 100);
        int within = 0;
        double se2 = 0.0, sd2 = 0.0;
        for (size_t i = 0; i < sm.t_s.size(); ++i) {
            const size_t j =
                std::min(truthT.size() - 1, static_cast<size_t>(std::lround(sm.t_s[i] * rateHz)));
            const double err = sm.bias_dps[i] - truthB[j];
            within += std::fabs(err) <= 2.0 * sm.bias_sigma_dps[i];
            se2 += err * err;
            double spread = truthB[j] - truthB[0];
            sd2 += spread * spread;
        }
        const double frac = double(within) / sm.t_s.size();
        qInfo("smoothed bias: rms error %.3g deg/s vs bias wander %.3g deg/s; within 2 sigma %.1f %%",
              std::sqrt(se2 / sm.t_s.size()), std::sqrt(sd2 / sm.t_s.size()), 100 * frac);
        QVERIFY(frac > 0.85);
        QVERIFY(std::sqrt(se2) < 0.5 * std::sqrt(sd2));
        QVERIFY(std::fabs(headingError(sm.estimate.heading_deg, 60.0)) < 4.0 * sm.estimate.sigma_deg);
    }
};

QTEST_GUILESS_MAIN(TestFilter)
#include "tst_filter.moc"
