#include "core/stream/event.h"

#include <array>
#include <utility>

namespace northseek::stream {

namespace {
constexpr std::array<std::pair<EventKind, const char*>, 8> kNames{{{EventKind::State, "state"},
                                                                   {EventKind::Move, "move"},
                                                                   {EventKind::Position, "position"},
                                                                   {EventKind::Fault, "fault"},
                                                                   {EventKind::Recovery, "recovery"},
                                                                   {EventKind::Estimate, "estimate"},
                                                                   {EventKind::Info, "info"},
                                                                   {EventKind::Error, "error"}}};
} // namespace

QString eventKindName(EventKind kind) {
    for (const auto& [k, name] : kNames)
        if (k == kind)
            return QLatin1String(name);
    return QStringLiteral("info");
}

std::optional<EventKind> parseEventKind(QStringView name) {
    for (const auto& [k, text] : kNames)
        if (name == QLatin1String(text))
            return k;
    return std::nullopt;
}

} // namespace northseek::stream
