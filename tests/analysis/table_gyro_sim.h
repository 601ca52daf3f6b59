#pragma once
// Several single-axis gyros on one level table (issue 17), from the closed form of METHOD.md section 2: a
// gyro at azimuth gamma reads the horizontal Earth rate A cos(psi + theta + gamma), its own bias and its own
// white noise. The x gyro's samples come from imu_sim.h (its y, z and accelerometers off); each further
// gyro's column is drawn here, row for row, with its own random stream.
#include "core/analysis/analysis.h"
#include "tests/math/northfinding/imu_sim.h"

#include <string>
#include <vector>

namespace nstest {

struct SimGyro {
    std::string name;
    double azimuth_deg = 0.0;
    double arw_deg_per_sqrt_h = 0.9;
    double bias_dps = 0.003;
};

struct TableGyroRun {
    std::vector<Sample> samples;
    std::vector<analysis::TableGyro> gyros; // each with its white-noise model
};

inline NoiseModel whiteModel(double arw) {
    NoiseModel m;
    m.arw_deg_per_sqrt_h = arw;
    return m;
}

inline TableGyroRun tableGyroRun(const std::vector<double>& tableDeg, const ImuSim& x,
                                 const std::vector<SimGyro>& others, std::uint64_t seed) {
    ImuSim s = x;
    s.y_axis = s.z_axis = s.accelerometers = false;
    noise::Random rng(seed);
    TableGyroRun run;
    run.samples = imuPlanSamples(tableDeg, s, rng);
    const double dt = 1.0 / s.rate_hz;
    for (std::size_t k = 0; k < others.size(); ++k) {
        const SimGyro& g = others[k];
        noise::Random own(seed * 7919 + k + 1);
        const double sigma = units::degPerSqrtHToDegPerSqrtS(g.arw_deg_per_sqrt_h) / std::sqrt(dt);
        const double c = std::cos(units::degToRad(g.azimuth_deg)),
                     sn = std::sin(units::degToRad(g.azimuth_deg));
        analysis::TableGyro t{g.name, g.azimuth_deg, {}, whiteModel(g.arw_deg_per_sqrt_h)};
        t.rates_dps.reserve(run.samples.size());
        for (const Sample& smp : run.samples) {
            // Body x and y of a level table: the axis at gamma reads w_x cos(gamma) + w_y sin(gamma).
            const Eigen::Vector3d w = bodyRate(s, smp.table_deg);
            t.rates_dps.push_back(w(0) * c + w(1) * sn + g.bias_dps + sigma * own.gaussian());
        }
        run.gyros.push_back(std::move(t));
    }
    return run;
}

} // namespace nstest
