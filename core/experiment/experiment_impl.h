#pragma once
// What the Experiment facade holds while it runs, shared by experiment.cpp (session, start, finish) and
// bench_wiring.cpp (drivers <-> sequencer). Private to core/experiment.
#include "core/experiment/experiment.h"
#include "core/io/emulators/simulated_bench.h"
#include "core/math/clock/angle_track.h"
#include "core/math/clock/clock_model.h"
#include "core/math/noise_model.h"
#include "core/recording/position_log.h"
#include "core/recording/session_writer.h"

#include <QJsonObject>
#include <QSet>
#include <QTemporaryDir>

#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

namespace northseek::experiment {

// Where the bench is on its way to the first move. Connecting: the ports are opening; Homing: both devices
// are up and the turntable seeks its reference (the sequencer is in RunState::Homing, bounded by the move
// timeout); Ready: the sequencer was told devicesConnected() and owns the run from there.
enum class BenchPhase { Connecting, Homing, Ready };

struct Experiment::Impl {
    recording::SessionWriter writer;
    recording::PositionLog positions; // positions.csv: every turntable position reply
    clock::ClockModel clockModel;     // host time -> gyro time, from the gyro samples' arrivals
    clock::ReplyTimer replyTimer;     // host time of each position reply's reading
    struct Reply {
        double host, deg, sent, received;
    };
    std::deque<Reply> replies; // position replies not yet placed on the gyro clock (bench_wiring.cpp)
    double newestGyroT = -std::numeric_limits<double>::infinity(); // the newest gyro sample's t_s so far
    std::function<void(bool all)> placeReplies;
    QJsonObject session;
    std::unique_ptr<QTemporaryDir> linkDir;
    std::unique_ptr<emulators::SimulatedBench> bench;
    std::unique_ptr<io::Turntable> table;
    std::unique_ptr<io::GyroSource> gyro;
    BenchPhase phase = BenchPhase::Connecting;
    bool tableUp = false, gyroUp = false;
    bool homed = false; // homed by this run (a table that reported a reference needs none)
    QSet<QString> lost;
    HeadingEstimate result;
    bool finished = false;
    std::optional<NoiseModel> sensorNoise; // the recorded sensor's
    StartFailure startFailure = StartFailure::None;
    QString storageError; // the session folder could not be created or written: the run stops on it
};

} // namespace northseek::experiment
