// The continuous estimator on a table with real motion (METHOD.md section 3.5): acceleration ramps and
// reversals read off the angles and left out, the table-rate leak (misalignment x rate) and a
// once-per-revolution wobble in proportion to the rate fitted when the direction alternates, and what is
// not separable with one direction. Noise-free cases against closed forms; a Monte Carlo for the sigma.
#include "core/math/northfinding/estimators.h"
#include "core/math/northfinding/planner.h"
#include "tests/math/northfinding/sim_helpers.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace northseek;
using namespace northseek::northfinding;
using namespace nstest;

namespace {

constexpr double kLat = 29.5;

struct Carousel {
    double rate_dps = 30.0;
    double accel_dps2 = 60.0;
    double reverse_every_rev = 0.0; // 0: one direction
    double duration_s = 600.0;
    double rate_hz = 10.0;
};

// The table starts at rest at 0 deg and accelerates at accel_dps2 (1 ms steps) towards +-rate_dps; the
// target rate changes sign each time the table has turned reverse_every_rev revolutions since the last
// reversal command. rate(t, theta, omega) gives the gyro output at the sample (true angle and rate).
std::vector<Sample> carousel(const Carousel& c, const std::function<double(double, double, double)>& rate) {
    std::vector<Sample> out;
    const long n = std::lround(c.duration_s * c.rate_hz);
    double theta = 0.0, omega = 0.0, target = c.rate_dps, segStart = 0.0, t = 0.0;
    const double step = 1e-3;
    for (long k = 0; k < n; ++k) {
        const double tNext = (k + 1) / c.rate_hz;
        while (t < tNext - 1e-12) {
            const double h = std::min(step, tNext - t);
            const double dv = std::clamp(target - omega, -c.accel_dps2 * h, c.accel_dps2 * h);
            theta += (omega + 0.5 * dv) * h;
            omega += dv;
            t += h;
            if (c.reverse_every_rev > 0.0 && std::fabs(theta - segStart) >= 360.0 * c.reverse_every_rev) {
                segStart = theta;
                target = -target;
            }
        }
        Sample s;
        s.t_s = tNext;
        s.table_deg = angles::wrap360(theta);
        s.rate_dps = rate(s.t_s, theta, omega);
        s.seq = static_cast<std::uint64_t>(k);
        out.push_back(s);
    }
    return out;
}

double earth(double headingDeg, double thetaDeg) {
    return units::horizontalEarthRateDegPerS(kLat) * std::cos(units::degToRad(headingDeg + thetaDeg));
}

bool hasDiagnostic(const HeadingEstimate& e, const char* text) {
    for (const auto& d : e.diagnostics)
        if (d.find(text) != std::string::npos)
            return true;
    return false;
}

double limitDeg(double arwDegPerSqrtH, double tS) {
    const double aDegPerH = units::degPerSToDegPerH(units::horizontalEarthRateDegPerS(kLat));
    return units::radToDeg(arwDegPerSqrtH * std::sqrt(2.0 / (tS / 3600.0)) / aDegPerH);
}

} // namespace

class TestContinuousMotion : public QObject {
    Q_OBJECT
private slots:
    void rampsAreLeftOut() {
        // A leak of 0.5 deg of misalignment: during the spin-up it is not constant, so a ramp kept in the
        // fit would bend the heading; steady rotation only leaves it in the bias. Noise-free: exact.
        const double k = -std::sin(units::degToRad(0.5));
        for (double h : {10.0, 135.0, 260.0}) {
            const auto samples = carousel(
                Carousel{}, [&](double, double th, double w) { return earth(h, th) + 0.01 + k * w; });
            ContinuousOptions o;
            o.latitude_deg = kLat;
            const HeadingEstimate e = estimateContinuous(samples, o);
            QVERIFY2(e.valid, e.error.c_str());
            QVERIFY2(std::fabs(headingError(e.heading_deg, h)) < 1e-6,
                     qPrintable(QString::number(e.heading_deg)));
            QVERIFY(hasDiagnostic(e, "table acceleration"));
            QVERIFY(hasDiagnostic(e, "one direction at one rate"));
        }
    }

    void leakAndWobbleSeparateWhenTheDirectionAlternates() {
        // Misalignment leak k r and a wobble r w cos(theta - theta_w), direction reversed every 2 turns.
        const double k = -std::sin(units::degToRad(0.5)), w = 2e-5, thw = units::degToRad(70.0);
        Carousel c;
        c.reverse_every_rev = 2.0;
        for (double h : {10.0, 135.0, 260.0}) {
            const auto samples = carousel(c, [&](double, double th, double r) {
                return earth(h, th) + 0.01 + k * r + r * w * std::cos(units::degToRad(th) - thw);
            });
            ContinuousOptions o;
            o.latitude_deg = kLat;
            const HeadingEstimate e = estimateContinuous(samples, o);
            QVERIFY2(e.valid, e.error.c_str());
            QVERIFY2(std::fabs(headingError(e.heading_deg, h)) < 1e-6,
                     qPrintable(QString::number(headingError(e.heading_deg, h))));
            QVERIFY(hasDiagnostic(e, "table-rate leak -0.00873"));
            QVERIFY(hasDiagnostic(e, "wobble 2e-05"));
        }
    }

    void wobbleWithOneDirectionIsTheEarthSignal() {
        // One direction: r w cos(theta - theta_w) = (r w cos theta_w) cos theta - (-r w sin theta_w) sin
        // theta moves (c, s) to (c + r w cos theta_w, s - r w sin theta_w); the heading follows exactly.
        const double w = 5e-6, thw = units::degToRad(70.0), r = 30.0;
        const double a = units::horizontalEarthRateDegPerS(kLat);
        for (double h : {10.0, 135.0, 260.0}) {
            const auto samples = carousel(Carousel{}, [&](double, double th, double rr) {
                return earth(h, th) + 0.01 + rr * w * std::cos(units::degToRad(th) - thw);
            });
            ContinuousOptions o;
            o.latitude_deg = kLat;
            const HeadingEstimate e = estimateContinuous(samples, o);
            QVERIFY2(e.valid, e.error.c_str());
            const double cc = a * std::cos(units::degToRad(h)) + r * w * std::cos(thw);
            const double ss = a * std::sin(units::degToRad(h)) - r * w * std::sin(thw);
            const double expected = angles::wrap360(units::radToDeg(std::atan2(ss, cc)));
            QVERIFY2(std::fabs(headingError(e.heading_deg, expected)) < 1e-6,
                     qPrintable(QString::number(headingError(e.heading_deg, expected))));
            QVERIFY(std::fabs(headingError(e.heading_deg, h)) > 1.0); // 30 deg/s x 5e-6 ~ 0.04 A
            QVERIFY(hasDiagnostic(e, "cannot be told from the Earth signal"));
        }
    }

    void alternatingSigmaIsHonest() {
        // White noise (ARW 0.45 deg/sqrt(h), 10 Hz), 20 min at 30 deg/s reversing every 2 turns with leak and
        // wobble present: rms error near the white-noise limit of the steady time, 95 % intervals cover.
        const double k = -std::sin(units::degToRad(0.3)), w = 1e-5, thw = units::degToRad(200.0);
        const double sigmaSample = units::degPerSqrtHToDegPerSqrtS(0.45) * std::sqrt(10.0);
        Carousel c;
        c.reverse_every_rev = 2.0;
        c.duration_s = 1200.0;
        noise::Random rng(424242);
        double se2 = 0.0, steady = 0.0;
        int hits = 0, runs = 0;
        for (int hi = 0; hi < 12; ++hi) {
            const double h = 30.0 * hi + 7.0;
            for (int rep = 0; rep < 12; ++rep) {
                const auto samples = carousel(c, [&](double, double th, double r) {
                    return earth(h, th) - 0.02 + k * r + r * w * std::cos(units::degToRad(th) - thw) +
                           sigmaSample * rng.gaussian();
                });
                ContinuousOptions o;
                o.latitude_deg = kLat;
                const HeadingEstimate e = estimateContinuous(samples, o);
                QVERIFY2(e.valid, e.error.c_str());
                const double err = headingError(e.heading_deg, h);
                se2 += err * err;
                hits += covers(e, h) ? 1 : 0;
                steady += e.total_time_s;
                ++runs;
            }
        }
        const double rms = std::sqrt(se2 / runs);
        const double limit = limitDeg(0.45, c.duration_s);
        qInfo(
            "alternating 30 deg/s, %d runs: rms %.3f deg, white-noise limit %.3f (20 min), coverage %.1f %%",
            runs, rms, limit, 100.0 * hits / runs);
        QVERIFY(rms / limit > 0.85 && rms / limit < 1.2);
        QVERIFY(static_cast<double>(hits) / runs >= 0.9 && static_cast<double>(hits) / runs <= 0.99);
    }

    void jitteredAnglesStaySteady() {
        // Polled angles with 0.2 deg of reply jitter sample to sample (a fast emulated run): the slopes'
        // noise sets the steady tolerance, so only the ramps are left out, the rate terms stay out with one
        // direction and come in with reversals, and the heading is exact up to the jitter's own effect.
        for (double every : {0.0, 1.0}) {
            Carousel c;
            c.rate_dps = 6.0;
            c.rate_hz = 100.0;
            c.reverse_every_rev = every;
            auto samples = carousel(c, [&](double, double th, double) { return earth(200.0, th) + 0.01; });
            noise::Random rng(99);
            for (Sample& s : samples)
                s.table_deg = angles::wrap360(s.table_deg + 0.2 * rng.gaussian());
            ContinuousOptions o;
            o.latitude_deg = kLat;
            const HeadingEstimate e = estimateContinuous(samples, o);
            QVERIFY2(e.valid, e.error.c_str());
            QVERIFY2(std::fabs(headingError(e.heading_deg, 200.0)) < 0.05,
                     qPrintable(QString::number(headingError(e.heading_deg, 200.0))));
            QCOMPARE(hasDiagnostic(e, "deg/s per deg/s: an axis"), every > 0.0); // the fitted leak
            double dropped = 0.0;
            for (const auto& d : e.diagnostics)
                if (d.find("table acceleration") != std::string::npos)
                    dropped = std::stod(d);
            // Spin-up plus, per reversal, 2 x 6 / 60 s of ramp and its windows: under 2.5 s a minute.
            QVERIFY2(dropped < 2.0 + 2.5 * (every > 0.0 ? 10.0 : 0.0), qPrintable(QString::number(dropped)));
        }
    }

    void misplacedAnglesAreCleaned() {
        // Polled angles through a loaded host at --accel 200 (issue #16): a quarter of the samples carry
        // angles degrees to tens of degrees off, in clusters of a tenth to half a second (a reply read late,
        // the clock model after a stall), and one 10 s stretch extrapolated at a wrong rate. Each steady
        // segment's line through all its angles replaces those: the heading is that of the clean angles
        // within a tenth of its sigma, not degrees away, and the estimate says how many were replaced.
        Carousel c;
        c.rate_hz = 100.0;
        c.duration_s = 1200.0;
        const double sigmaSample = units::degPerSqrtHToDegPerSqrtS(0.45) * std::sqrt(c.rate_hz);
        noise::Random rng(16);
        const auto clean = carousel(c, [&](double, double th, double) {
            return earth(110.0, th) + 0.01 + sigmaSample * rng.gaussian();
        });
        auto bad = clean;
        std::size_t corrupted = 0;
        for (std::size_t i = 1000; i + 60 < bad.size();) {
            const std::size_t len = 10 + static_cast<std::size_t>(40.0 * rng.uniform());
            const double off = (rng.uniform() < 0.5 ? -1.0 : 1.0) * (5.0 + 55.0 * rng.uniform());
            for (std::size_t k = i; k < i + len; ++k)
                bad[k].table_deg = angles::wrap360(bad[k].table_deg + off);
            corrupted += len;
            i += len + static_cast<std::size_t>(90.0 * rng.uniform());
        }
        for (std::size_t k = 60000; k < 61000; ++k) // 10 s at 20 deg/s too slow, from the angle at its start
            bad[k].table_deg = angles::wrap360(clean[60000].table_deg - 10.0 * (bad[k].t_s - bad[60000].t_s));
        corrupted += 1000;
        ContinuousOptions o;
        o.latitude_deg = kLat;
        const HeadingEstimate ec = estimateContinuous(clean, o);
        const HeadingEstimate eb = estimateContinuous(bad, o);
        QVERIFY2(ec.valid && eb.valid, eb.error.c_str());
        qInfo("%.0f %% of the angles corrupted: heading %.3f deg (clean %.3f), sigma %.3f (clean %.3f)",
              100.0 * static_cast<double>(corrupted) / static_cast<double>(bad.size()), eb.heading_deg,
              ec.heading_deg, eb.sigma_deg, ec.sigma_deg);
        QVERIFY(static_cast<double>(corrupted) > 0.2 * static_cast<double>(bad.size()));
        QVERIFY2(std::fabs(headingError(eb.heading_deg, ec.heading_deg)) < 0.1 * ec.sigma_deg,
                 qPrintable(QString::number(headingError(eb.heading_deg, ec.heading_deg))));
        QVERIFY(eb.sigma_deg < 1.1 * ec.sigma_deg);
        QVERIFY(hasDiagnostic(eb, "replaced by it"));
        QVERIFY(!hasDiagnostic(ec, "replaced by it"));
    }

    void steadyAccelerationFallsBackToNoRateTerms() {
        // A table accelerating slowly all the time (1 deg/s^2 from rest) passes as steady, but its rate is
        // then the time term again: the rate terms are dropped, with a diagnostic, rather than the run lost.
        Carousel c;
        c.rate_dps = 1e6;
        c.accel_dps2 = 1.0;
        c.duration_s = 120.0;
        const auto samples = carousel(c, [](double, double th, double) { return earth(40.0, th) + 0.01; });
        const HeadingEstimate e = estimateContinuous(samples, ContinuousOptions{});
        QVERIFY2(e.valid, e.error.c_str());
        QVERIFY(std::fabs(headingError(e.heading_deg, 40.0)) < 1e-6);
        QVERIFY(hasDiagnostic(e, "rate terms left out"));
    }

    void plannerCountsTheReversalRamps() {
        // White noise only: sigma = ARW sqrt(2 / T) / A with T the steady time, i.e. the rotation less one
        // ramp through zero (2 |rate| / accel) and four quarter-second windows per reversal.
        NoiseModel white;
        white.arw_deg_per_sqrt_h = 0.45;
        SchemeParameters p{Scheme::Continuous, 0, 0, 5.0, 30.0};
        p.reverse_every_revolutions = 4.0;
        p.table_accel_dps2 = 60.0;
        QCOMPARE(reversalLossS(p), 2.0);
        const double total = 7205.0, rot = 7200.0;
        const double reversals = std::floor(rot * (30.0 / 360.0) / 4.0); // 150
        const double expected = limitDeg(0.45, rot - reversals * 2.0);
        QVERIFY(std::fabs(predictSigmaDeg(p, white, kLat, total) / expected - 1.0) < 1e-12);
        // The recommendation keeps under the table's limit and loses at most 5 % to ramps.
        PlanRequest req;
        req.noise = sensorPreset("scc1300")->noise;
        req.latitude_deg = kLat;
        const SchemeParameters c = recommendCarousel(req, 20.0, 60.0);
        QVERIFY(c.rotation_rate_dps <= 20.0);
        QVERIFY(c.reverse_every_revolutions >= 1.0);
        QVERIFY(reversalLossS(c) <= 0.05 * c.reverse_every_revolutions * 360.0 / c.rotation_rate_dps + 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestContinuousMotion)
#include "tst_continuous_motion.moc"
