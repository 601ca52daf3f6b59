#pragma once
// The second kind of record on the stream (docs/ARCHITECTURE.md): what happened, when. Events go to
// events.csv, to the GUI's log and the report, and come back on replay, in the order the live run raised
// them. The kind is typed: every consumer switches on EventKind, and only events.csv spells it.
#include <QString>

#include <limits>
#include <optional>

namespace northseek::stream {

enum class EventKind {
    State,    // the sequencer changed state ("dwelling")
    Move,     // a move, rotation or homing was asked for or finished
    Position, // a position's data was completed
    Fault,    // something went wrong that the run may recover from (link lost, data gap)
    Recovery, // ... and how it recovered (reconnected, position repeated)
    Estimate, // a heading estimate
    Info,     // anything else a user may want to read
    Error,    // the run failed, or a recorded file was damaged
};

// The spelling in events.csv: "state", "move", "position", "fault", "recovery", "estimate", "info", "error".
QString eventKindName(EventKind kind);
// The inverse; nullopt for anything else (exact, lower case).
std::optional<EventKind> parseEventKind(QStringView name);

struct Event {
    double t_s =
        std::numeric_limits<double>::quiet_NaN(); // gyro clock (the experiment clock); NaN: no sample yet
    qint64 host_ms = 0;                           // host wall clock, ms since the epoch (for people)
    EventKind kind = EventKind::Info;
    int position = -1; // plan step the event concerns; -1: none
    QString message;   // one line a user can read

    // A fault or an error: what the log, the CLI and the report single out.
    bool isProblem() const { return kind == EventKind::Fault || kind == EventKind::Error; }
};

} // namespace northseek::stream
