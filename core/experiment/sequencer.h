#pragma once
// The sequencer: the state machine that carries out a Plan, and the live StreamSource (core/stream). It knows
// nothing about ports; it is fed gyro samples (addSamples) and turntable outcomes (moveFinished, moveFailed,
// tableAngle) and device faults, and asks for moves (moveRequested, rotateRequested, stopRequested). Device
// time is the experiment clock: warm-up, settle and dwell are counted on the samples' t_s, so a bench running
// 200x faster than real time gives the same run, sooner. Every sample it passes on (samplesReady) carries its
// phase, position and table angle. The states are stream::RunState (core/stream/run_state.h).
#include "core/experiment/plan.h"
#include "core/math/clock/angle_track.h"
#include "core/stream/event.h"
#include "core/stream/heading_estimate.h"
#include "core/stream/run_state.h"
#include "core/stream/sample.h"
#include "core/stream/stream_source.h"

#include <QSet>
#include <QTimer>
#include <QVector>

#include <deque>
#include <functional>
#include <limits>
#include <vector>

namespace northseek::experiment {

class Sequencer : public stream::StreamSource {
    Q_OBJECT
public:
    using State = stream::RunState;

    // Heading from the data-phase samples so far (`final` true once, at the end). The experiment facade
    // passes the north-finding estimator; without one the sequencer still runs and records, but estimates
    // nothing.
    using Estimator = std::function<HeadingEstimate(const std::vector<Sample>& recorded, bool final)>;

    struct Options {
        double reconnectTimeoutS = 30.0; // host seconds to wait for a faulted device before failing
        double connectTimeoutS = 30.0;   // host seconds from start() to devicesConnected()
        double moveTimeoutS = 120.0; // host seconds per move (the driver's own timeout usually fires first)
        // Gaps are data, not failures: a hole in the gyro stream is recorded (an event, GapStats) and the
        // dwell goes on (the estimators use each sample's own t_s). A dwell is repeated only when its holes
        // add up to more than gapRepeatFraction of the dwell or gapRepeatS seconds, whichever is less; at
        // most maxGapRepeats times per run, and the repeats may throw away at most maxGapRepeatTimeS of gyro
        // time in total (0: the plan's gyro time). Past either limit the run fails, saying why.
        double gapRepeatFraction = 0.10;
        double gapRepeatS = 30.0;
        int maxGapRepeats = 3;
        double maxGapRepeatTimeS = 0.0;
        Estimator estimator;
        // The measured table angle (issue #16): while rotating, a sample waits until a table reading at or
        // after its time has arrived (tablePosition) and its angle is interpolated between readings. One that
        // no reading has covered after angleHoldS of later gyro time is extrapolated from the last readings
        // (at most angleExtrapolateS past them), else modelled from the command.
        double angleHoldS = 10.0;
        double angleExtrapolateS = 10.0;
        double angleMaxGapS = 10.0; // readings further apart are not interpolated across (extrapolated)
        // A rotating sample's angle is fitted through every reading within this many gyro seconds either
        // side, and at least angleFitMinEachSide readings each side up to angleFitMaxHalfWindowS
        // (AngleTrack::fittedAt: a robust local quadratic), so it waits until readings reach that far;
        // interpolated between the two readings either side only where the fit cannot be made. 0: always
        // interpolated.
        double angleFitHalfWindowS = 2.0;
        double angleFitMaxHalfWindowS = 10.0;
        std::size_t angleFitMinEachSide = 8;
        // false: a static plan's samples are passed on but not kept (recordedSamples() stays empty). Its
        // hours of samples are the recorder's business, and `simulate` of a 7-hour 1 kHz run would otherwise
        // hold 1.8 GB. Plans with positions or rotation keep them regardless: their dwell means and
        // estimates are computed from them.
        bool keepStream = true;
    };

    // What the holes in the gyro stream cost the run so far (session.json "gaps").
    struct GapStats {
        qint64 gaps = 0;          // holes seen (an interval over 1.5 times the last normal one)
        qint64 missedSamples = 0; // samples missing in them, at the interval before each hole
        double missingS = 0.0;    // gyro time missing in them, s
        double longestS = 0.0;    // the longest hole's missing time, s
        int repeats = 0;          // positions repeated because their dwell lost too much
        double repeatLostS = 0.0; // gyro time those repeats threw away, s
    };

    explicit Sequencer(const Plan& plan, const Options& options, QObject* parent = nullptr);
    Sequencer(const Plan& plan, QObject* parent = nullptr);

    State state() const { return state_; }

    // A rotation step is under way (commanded, spinning up or turning).

    bool isRotating() const { return rotating_; }
    static QString stateName(State s) { return stream::runStateName(s); } // as in events.csv
    bool isRunning() const;                                               // neither idle nor finished
    bool isFinished() const;                                              // done, failed or aborted
    const Plan& plan() const { return plan_; }
    const std::vector<PlanStep>& steps() const { return steps_; }
    int currentPosition() const { return step_; } // index into steps(); -1 before the first
    HeadingEstimate lastEstimate() const { return estimate_; }
    QString finishMessage() const { return finishMessage_; }
    double lastTimeS() const { return lastT_; } // gyro time of the last sample (NaN before any)
    double elapsedS() const;                    // gyro time since the first recorded sample
    double remainingS() const;                  // gyro time the plan still needs (without table travel)
    const std::vector<Sample>& recordedSamples() const { return stream_; } // everything emitted so far
    std::vector<Sample> dataSamples() const; // the dwell-phase samples among them (a copy)
    // White-noise extrapolation of the live sigma to the plan's target: T * (sigma / target)^2 - T, from
    // sigma = ARW sqrt(2/T) / A (METHOD.md section 4). NaN without a target or an estimate.
    double timeToTargetS() const;
    const GapStats& gapStats() const { return gaps_; }
    // Where the rotating samples' table_deg came from: interpolated between readings, extrapolated past the
    // last one, or modelled from the command (rate x time since the first sample after it).
    struct AngleStats {
        qint64 measured = 0, extrapolated = 0, commanded = 0;
        qint64 readings = 0; // table readings received (tablePosition)
        // Of the measured: fitted through the readings around them (the rest interpolated); the sum of the
        // fits' robust scatter (its mean: how far a reading typically sits off the fitted curve, deg) and of
        // the readings the fits gave no weight, per fit.
        qint64 fitted = 0;
        double fitScaleSumDeg = 0.0, fitRejectedSum = 0.0, fitUsedSum = 0.0;
    };
    const AngleStats& angleStats() const { return angleStats_; }
    // "measured" when most rotating samples were interpolated or extrapolated from readings, else
    // "commanded" (also for plans that never rotate).
    QString tableAngleSource() const;

public slots:
    void start(); // idle -> connecting
    // connecting -> homing: the bench homes the turntable before the first move. The connect timeout stops;
    // the move timeout bounds the homing instead (a long homing is not a connection that failed).
    void homingStarted();
    void devicesConnected(); // connecting or homing -> warm-up or the first move
    void addSamples(const QVector<northseek::Sample>& raw);
    void
    moveFinished(double tableDeg); // the table reports it reached the last requested target (at tableDeg)
    void moveFailed(const QString& reason);
    void tableAngle(double deg); // position polls; used for samples taken while moving
    // One table reading on the gyro clock (t_s: gyro time of the reading, deg: the table's reading, wrapped
    // or not). Readings must come in increasing t_s; while rotating they give every sample its angle.
    // timeUncS: how far t_s may be off (half the query's round trip on the gyro clock; NaN: not known).
    void tablePosition(double t_s, double deg, double timeUncS = std::numeric_limits<double>::quiet_NaN());
    // The bench will send readings (tablePosition): hold rotating samples for them from the rotation's first
    // sample, even before the first reading has been placed on the gyro clock.
    void expectTableReadings() { expectReadings_ = true; }
    void deviceLost(const QString& device, const QString& reason);
    void deviceRestored(const QString& device);
    void pause();
    void resume();
    void abort(const QString& reason = QString());
    void fail(const QString& reason);
    // A hole in the gyro stream the driver detected. The sequencer sees every hole itself in the samples'
    // t_s (and the driver's report can arrive before the samples that precede it, or count a rate change as
    // missing samples), so this only counts what drivers reported; the gap policy acts on t_s.
    void dataGap(double t_s, qint64 missedSamples);
    qint64 driverReportedMissing() const { return driverMissed_; }
    // While connecting: what a device last said ("cannot open /dev/ttyUSB0: Permission denied"); empty once
    // it is up. The connect timeout names every device still down, its port and this.
    void connectStatus(const QString& device, const QString& port, bool up, const QString& detail);
    // An event from elsewhere (driver warnings), stamped with the experiment clock and the current position.
    void note(northseek::stream::EventKind kind, const QString& message);

signals:
    // Commands for the bench.
    void moveRequested(double tableDeg);
    void rotateRequested(double rateDps);
    void stopRequested();

private:
    void setState(State s);
    void raise(stream::EventKind kind, const QString& message, int position = -1);
    void beginStep(int step);
    void beginData();
    void stepDataDone();
    void finishRun();
    void flushOut();
    void repeatAfterGap(const QString& why);
    struct Hole {
        double from = 0.0, to = 0.0; // the samples either side
        double dt = 0.0;             // the normal interval before it
    };
    void checkInterval(double t);
    void recordHole(const Hole& h, bool applyPolicy);
    // Short holes (a lost line or a few) are said as one event per 30 s of gyro time, per step and at the
    // end, not one each: 1 % loss is ~1 hole a second, which buried the event log under thousands of faults.
    void flushShortGaps();
    void enterPaused(const QString& why);
    void resumeFromPause();
    // measuredDeg: the sample's table angle from the readings (NaN: the sequencer's own, as before).
    void markAndRoute(Sample& s, double measuredDeg = std::numeric_limits<double>::quiet_NaN());
    void releaseHeld(); // samples held for a table reading, in order, as far as readings cover them
    bool settleSteady() const;
    void updateEstimate(bool final);
    double now() const { return lastT_; }

    Plan plan_;
    Options opt_;
    std::vector<PlanStep> steps_;
    State state_ = State::Idle;
    State pausedFrom_ = State::Idle;
    bool userPaused_ = false;
    QSet<QString> lost_;
    int step_ = -1;
    double tableDeg_;          // last known table angle
    double phaseStartT_ = 0.0; // gyro time the current warm-up/settle/dwell began (first sample)
    bool phaseStarted_ = false;
    double firstT_ = 0.0;
    bool haveFirst_ = false;
    double lastT_;
    double dt_ = 0.0;              // last normal sample interval, s
    bool havePendingHole_ = false; // a long interval waiting for the next one: hole, or a new rate?
    Hole pendingHole_;
    GapStats gaps_;
    struct ShortGaps {
        qint64 gaps = 0, samples = 0;
        double missingS = 0.0, sinceT = 0.0, longestS = 0.0;
    } shortGaps_;                // not yet said
    double attemptGapS_ = 0.0;   // gyro time missing in the current attempt of the current step
    double attemptStartT_ = 0.0; // gyro time the current attempt of the step began
    qint64 driverMissed_ = 0;
    double rotateStartT_ = 0.0; // continuous: gyro time of the first sample after the rotate command
    double rotateStartDeg_ = 0.0;
    clock::AngleTrack track_;     // table readings on the gyro clock
    std::deque<Sample> held_;     // rotating samples waiting for a reading at or after them
    bool expectReadings_ = false; // the bench sends readings (tablePosition): hold rotating samples for them
    AngleStats angleStats_;
    bool rotating_ = false;
    bool rotateStarted_ = false;
    double lastProgressT_ = -1e300;
    double lastLiveEstimateT_ = 0.0;
    std::vector<double> settleRates_; // settle_detect: rates since the settle began
    std::vector<Sample> stream_;
    QVector<Sample> out_; // marked samples of the batch being processed, not yet emitted
    int positionsDone_ = 0;
    // Continuous plans with reverse_every_revolutions: the rate now commanded (its sign flips at each
    // reversal) and the gyro time of the next reversal (NaN until the rotation has started).
    double rotateRateDps_ = 0.0;
    double nextReverseT_ = std::numeric_limits<double>::quiet_NaN();
    void reverseWhenDue(double t);
    HeadingEstimate estimate_;
    QString finishMessage_;
    struct ConnectStatus {
        QString port, detail;
        bool up = false;
    };
    std::vector<std::pair<QString, ConnectStatus>> connectStatus_; // in the order devices reported
    QString connectTimeoutMessage() const;
    QTimer deadline_; // connect / reconnect / move timeouts, host time
    QString deadlineWhat_;
};

} // namespace northseek::experiment
