#pragma once
// The one stream a run is (docs/ARCHITECTURE.md), after Bluesky's document stream and QGroundControl's
// LinkInterface / LogReplayLink: samples, events and estimates, in the order they happened, with the run's
// state and progress. The live sequencer (and the Experiment facade that re-emits it) and a replay of a
// recorded session are both StreamSources, so the recorder, the live view, the plots and the CLI bind to one
// interface and cannot tell a replay from a run. Order contract: an event is emitted after every sample that
// came before it (its t_s), so a consumer sees exactly what the live run saw.
#include "core/stream/event.h"
#include "core/stream/heading_estimate.h"
#include "core/stream/run_state.h"
#include "core/stream/sample.h"

#include <QObject>
#include <QVector>

namespace northseek::stream {

class StreamSource : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

signals:
    void stateChanged(northseek::stream::RunState state, northseek::stream::RunState previous);
    // position: index of the plan step now running; elapsed / remaining on the gyro clock, s.
    void progress(int position, int count, double elapsedS, double remainingS);
    void samplesReady(const QVector<northseek::Sample>& samples);
    void eventRaised(const northseek::stream::Event& event);
    void estimateUpdated(const northseek::HeadingEstimate& estimate);
    // Once, when the run is over (done, failed, aborted); `message` says why for failed / aborted.
    void finished(northseek::stream::RunState state, const QString& message);
};

} // namespace northseek::stream
