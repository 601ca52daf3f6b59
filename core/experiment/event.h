#pragma once
// The second half of the stream (ARCHITECTURE.md): what happened, when. Events go to events.csv, to the GUI's
// log, and come back on replay. Header-only so the recorder (core/recording) can write them without linking
// the experiment room.
#include <QString>

#include <limits>

namespace northseek::experiment {

struct Event {
    double t_s =
        std::numeric_limits<double>::quiet_NaN(); // gyro clock (the experiment clock); NaN: no sample yet
    qint64 host_ms = 0;                           // host wall clock, ms since the epoch (for people)
    QString kind;      // "state" | "move" | "position" | "fault" | "recovery" | "estimate" | "info" | "error"
    int position = -1; // plan step the event concerns; -1: none
    QString message;   // one line a user can read
};

} // namespace northseek::experiment
