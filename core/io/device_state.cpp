#include "core/io/device_state.h"

#include <QCoreApplication>

namespace northseek::io {

QString deviceStateText(DeviceState state) {
    switch (state) {
    case DeviceState::Disconnected:
        return QCoreApplication::translate("northseek::io", "disconnected");
    case DeviceState::Connecting:
        return QCoreApplication::translate("northseek::io", "connecting");
    case DeviceState::Connected:
        return QCoreApplication::translate("northseek::io", "connected");
    case DeviceState::Reconnecting:
        return QCoreApplication::translate("northseek::io", "reconnecting");
    case DeviceState::Failed:
        return QCoreApplication::translate("northseek::io", "failed");
    }
    return {};
}

bool DeviceIdentity::sameDevice(const DeviceIdentity& other) const {
    if (!serial.isEmpty() && !other.serial.isEmpty())
        return serial == other.serial;
    return model == other.model;
}

QString DeviceIdentity::text() const {
    QString out = protocol;
    if (!model.isEmpty())
        out += QLatin1Char(' ') + model;
    if (!serial.isEmpty())
        out += QStringLiteral(" s/n ") + serial;
    if (!firmware.isEmpty())
        out += QStringLiteral(" fw ") + firmware;
    if (!port.isEmpty())
        out += QStringLiteral(" on ") + port;
    return out.trimmed();
}

} // namespace northseek::io
