#pragma once
// Where a run is, as every source of the stream reports it (the live sequencer, a replay) and as events.csv
// spells it.
//
//   idle -> connecting -> [homing] -> [warm-up] -> { moving -> settling -> dwelling }* -> computing -> done
//   any running state -> paused (pause(), or a device fault) -> back to the interrupted position, repeated
//   any -> failed (move error, no reconnect in time) | aborted (abort())
#include <QString>

namespace northseek::stream {

enum class RunState {
    Idle,
    Connecting, // waiting for both devices (bounded by the connect timeout)
    Homing,     // the turntable seeks its reference mark (bounded by the move timeout, not the connect one)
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

// "idle", "connecting", "homing", "warm-up", "moving", "settling", "dwelling", "computing", "done", "paused",
// "failed", "aborted".
QString runStateName(RunState state);
inline bool isFinalState(RunState s) {
    return s == RunState::Done || s == RunState::Failed || s == RunState::Aborted;
}

} // namespace northseek::stream
