#include "core/stream/run_state.h"

namespace northseek::stream {

QString runStateName(RunState s) {
    switch (s) {
    case RunState::Idle:
        return QStringLiteral("idle");
    case RunState::Connecting:
        return QStringLiteral("connecting");
    case RunState::Homing:
        return QStringLiteral("homing");
    case RunState::WarmUp:
        return QStringLiteral("warm-up");
    case RunState::Moving:
        return QStringLiteral("moving");
    case RunState::Settling:
        return QStringLiteral("settling");
    case RunState::Dwelling:
        return QStringLiteral("dwelling");
    case RunState::Computing:
        return QStringLiteral("computing");
    case RunState::Done:
        return QStringLiteral("done");
    case RunState::Paused:
        return QStringLiteral("paused");
    case RunState::Failed:
        return QStringLiteral("failed");
    case RunState::Aborted:
        return QStringLiteral("aborted");
    }
    return {};
}

} // namespace northseek::stream
