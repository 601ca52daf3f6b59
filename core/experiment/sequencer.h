#pragma once
// The sequencer: the state machine that carries out a Plan. It knows nothing about ports; it is fed gyro
// samples (addSamples) and turntable outcomes (moveFinished, moveFailed, tableAngle) and device faults, and
// asks for moves (moveRequested, rotateRequested, stopRequested). Device time is the experiment clock:
// warm-up, settle and dwell are counted on the samples' t_s, so a bench running 200x faster than real time
// gives the same run, sooner. Every sample it passes on (samplesReady) carries its phase, position and table
// angle.
//
//   idle -> connecting -> [warm-up] -> { moving -> settling -> dwelling }* -> computing -> done
//   any running state -> paused (pause(), or a device fault) -> back to the interrupted position, repeated
//   any -> failed (move error, no reconnect in time) | aborted (abort())
#include "core/experiment/event.h"
#include "core/experiment/plan.h"
#include "core/math/northfinding/heading_estimate.h"
#include "core/math/sample.h"

#include <QElapsedTimer>
#include <QObject>
#include <QSet>
#include <QTimer>
#include <QVector>

#include <functional>
#include <vector>

// Qt 6 registers the argument types of signals itself (moc), so no Q_DECLARE_METATYPE here: the io room may
// declare Sample's and a second declaration would not compile.
namespace northseek::experiment {

class Sequencer : public QObject {
    Q_OBJECT
public:
    enum class State {
        Idle,
        Connecting,
        WarmUp,
        Moving,
        Settling,
        Dwelling,
        Computing,
        Done,
        Paused,
        Failed,
        Aborted
    };
    Q_ENUM(State)

    // Heading from the data-phase samples so far (`final` true once, at the end). The experiment facade
    // passes the north-finding estimator; without one the sequencer still runs and records, but estimates
    // nothing.
    using Estimator = std::function<HeadingEstimate(const std::vector<Sample>& recorded, bool final)>;

    struct Options {
        double reconnectTimeoutS = 30.0; // host seconds to wait for a faulted device before failing
        double connectTimeoutS = 30.0;   // host seconds from start() to devicesConnected()
        double moveTimeoutS = 120.0; // host seconds per move (the driver's own timeout usually fires first)
        Estimator estimator;
    };

    explicit Sequencer(const Plan& plan, const Options& options, QObject* parent = nullptr);
    Sequencer(const Plan& plan, QObject* parent = nullptr);

    State state() const { return m_state; }
    static QString stateName(State s); // "idle", "connecting", "warm-up", "moving", ... as in events.csv
    bool isRunning() const;            // neither idle nor finished
    bool isFinished() const;           // done, failed or aborted
    const Plan& plan() const { return m_plan; }
    const std::vector<PlanStep>& steps() const { return m_steps; }
    int currentPosition() const { return m_step; } // index into steps(); -1 before the first
    HeadingEstimate lastEstimate() const { return m_estimate; }
    QString finishMessage() const { return m_finishMessage; }
    double lastTimeS() const { return m_lastT; } // gyro time of the last sample (NaN before any)
    double elapsedS() const;                     // gyro time since the first recorded sample
    double remainingS() const;                   // gyro time the plan still needs (without table travel)
    const std::vector<Sample>& dataSamples() const { return m_data; }       // every dwell-phase sample so far
    const std::vector<Sample>& recordedSamples() const { return m_stream; } // everything emitted so far
    // White-noise extrapolation of the live sigma to the plan's target: T * (sigma / target)^2 - T, from
    // sigma = ARW sqrt(2/T) / A (METHOD.md section 4). NaN without a target or an estimate.
    double timeToTargetS() const;

public slots:
    void start();            // idle -> connecting
    void devicesConnected(); // connecting -> warm-up or the first move
    void addSamples(const QVector<northseek::Sample>& raw);
    void
    moveFinished(double tableDeg); // the table reports it reached the last requested target (at tableDeg)
    void moveFailed(const QString& reason);
    void tableAngle(double deg); // position polls; used for samples taken while moving
    void deviceLost(const QString& device, const QString& reason);
    void deviceRestored(const QString& device);
    void pause();
    void resume();
    void abort(const QString& reason = QString());
    void fail(const QString& reason);
    // A hole in the gyro stream the driver detected (the sequencer also sees jumps in t_s itself): during a
    // settle or dwell the position is done again, so every dwell is one contiguous stretch of data.
    void dataGap(double t_s, qint64 missedSamples);
    // An event from elsewhere (driver warnings), stamped with the experiment clock and the current position.
    void note(const QString& kind, const QString& message);

signals:
    void stateChanged(northseek::experiment::Sequencer::State state,
                      northseek::experiment::Sequencer::State previous);
    void progress(int position, int count, double elapsedS, double remainingS);
    void samplesReady(const QVector<northseek::Sample>& samples);
    void eventRaised(const northseek::experiment::Event& event);
    void estimateUpdated(const northseek::HeadingEstimate& estimate);
    // Once, on done/failed/aborted. `message` says why for failed/aborted.
    void finished(northseek::experiment::Sequencer::State state, const QString& message);
    // Commands for the bench.
    void moveRequested(double tableDeg);
    void rotateRequested(double rateDps);
    void stopRequested();

private:
    void setState(State s);
    void raise(const QString& kind, const QString& message, int position = -1);
    void beginStep(int step);
    void beginData();
    void stepDataDone();
    void finishRun();
    void flushOut();
    void repeatAfterGap(const QString& why);
    void enterPaused(const QString& why);
    void resumeFromPause();
    void markAndRoute(Sample& s);
    bool settleSteady() const;
    void updateEstimate(bool final);
    double now() const { return m_lastT; }

    Plan m_plan;
    Options m_opt;
    std::vector<PlanStep> m_steps;
    State m_state = State::Idle;
    State m_pausedFrom = State::Idle;
    bool m_userPaused = false;
    QSet<QString> m_lost;
    int m_step = -1;
    double m_tableDeg;          // last known table angle
    double m_phaseStartT = 0.0; // gyro time the current warm-up/settle/dwell began (first sample)
    bool m_phaseStarted = false;
    double m_firstT = 0.0;
    bool m_haveFirst = false;
    double m_lastT;
    double m_dt = 0.0;           // last sample interval, s
    double m_rotateStartT = 0.0; // continuous: gyro time of the first sample after the rotate command
    double m_rotateStartDeg = 0.0;
    bool m_rotating = false;
    bool m_rotateStarted = false;
    double m_lastProgressT = -1e300;
    double m_lastLiveEstimateT = 0.0;
    std::vector<double> m_settleRates; // settle_detect: rates since the settle began
    std::vector<Sample> m_data;
    std::vector<Sample> m_stream;
    QVector<Sample> m_out; // marked samples of the batch being processed, not yet emitted
    int m_positionsDone = 0;
    HeadingEstimate m_estimate;
    QString m_finishMessage;
    QTimer m_deadline; // connect / reconnect / move timeouts, host time
    QString m_deadlineWhat;
};

} // namespace northseek::experiment
