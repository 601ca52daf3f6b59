#include "core/experiment/model_bench.h"

#include <cmath>

namespace northseek::experiment {

ModelBench::ModelBench(const ModelBenchOptions& options, QObject* parent) : QObject(parent), m_opt(options) {
    m_gyro =
        std::make_unique<noise::GyroModel>(m_opt.sensor, m_opt.heading_deg, m_opt.latitude_deg, m_opt.seed);
    noise::TurntableParams tp = m_opt.table;
    tp.seed = m_opt.seed * 0x9E3779B97F4A7C15ULL + 1; // independent of the gyro's streams, same for a seed
    m_table = std::make_unique<noise::TurntableModel>(tp);
    if (m_opt.batchSamples < 1)
        m_opt.batchSamples = 1;
}

ModelBench::~ModelBench() = default;

Sequencer::State ModelBench::run(Sequencer& seq, const Tick& tick) {
    const QMetaObject::Connection c1 = connect(&seq, &Sequencer::moveRequested, this, [this](double deg) {
        m_table->moveAbsolute(deg);
        m_moving = true;
    });
    const QMetaObject::Connection c2 =
        connect(&seq, &Sequencer::rotateRequested, this, [this](double dps) { m_table->moveVelocity(dps); });
    const QMetaObject::Connection c3 =
        connect(&seq, &Sequencer::stopRequested, this, [this] { m_table->stop(); });

    const double rateHz = m_opt.sensor.rate_hz > 0.0 ? m_opt.sensor.rate_hz : 100.0;
    const double dt = 1.0 / rateHz;
    const double guard =
        m_opt.maxGyroTimeS > 0.0 ? m_opt.maxGyroTimeS : 2.0 * planGyroTimeS(seq.plan()) + 3600.0;
    seq.start();
    seq.devicesConnected();
    QVector<Sample> batch;
    batch.reserve(m_opt.batchSamples);
    while (!seq.isFinished() && m_t < guard) {
        const bool gyroOn = !tick || tick(m_t);
        if (seq.isFinished())
            break;
        batch.clear();
        for (int i = 0; i < m_opt.batchSamples; ++i) {
            // The sample at t = k dt integrates the table over the preceding interval.
            const double tNext = static_cast<double>(m_seq + 1) * dt;
            m_table->advance(tNext - m_table->time_s());
            m_t = tNext;
            const double rate = m_gyro->rateAt(m_t, m_table->true_position_deg(), m_table->velocity_dps());
            ++m_seq;
            if (!gyroOn)
                continue;
            Sample s;
            s.t_s = m_t;
            s.rate_dps = rate;
            s.temp_c = m_gyro->lastTruth().temperature_c;
            s.seq = m_seq - 1;
            batch.append(s);
        }
        if (!batch.isEmpty())
            seq.addSamples(batch);
        if (!m_moving)
            continue;
        seq.tableAngle(m_table->position_deg());
        if (!m_table->busy()) {
            m_moving = false;
            seq.moveFinished(m_table->position_deg());
        }
    }
    if (!seq.isFinished())
        seq.fail(QStringLiteral("simulation guard: the plan did not finish within %1 s of simulated time")
                     .arg(guard));
    disconnect(c1);
    disconnect(c2);
    disconnect(c3);
    return seq.state();
}

} // namespace northseek::experiment
