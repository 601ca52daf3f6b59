#pragma once
// Connection state and identity shared by every device (turntables and gyros). QtCore only.
#include <QMetaType>
#include <QString>

namespace northseek::io {

enum class DeviceState {
    Disconnected, // not opened, or closed on request
    Connecting,   // port opening, identity being read
    Connected,    // identified and usable
    Reconnecting, // link lost (hang-up, read error, watchdog); retrying with back-off
    Failed        // gave up (port missing for too long, wrong device on the port, bad settings)
};

// Short, translatable text for the UI: "disconnected", "connecting", "connected", "reconnecting", "failed".
QString deviceStateText(DeviceState state);

// What a device says it is. Reconnection checks this, not the port's position in a list: a different serial
// number on the same path is a different device and is refused.
struct DeviceIdentity {
    QString protocol; // "zaber" | "grbl" | "gyr" | "csv" | "murata" | "vectornav"
    QString model;    // "X-RSW60A (deviceid 50081)", "VN-100T", "Grbl 1.1h", "$GYR bridge (1 axis)"
    QString serial;   // device serial number when the protocol has one; empty otherwise
    QString firmware; // version text when known
    QString port;     // path it was opened on

    bool isEmpty() const { return model.isEmpty() && serial.isEmpty(); }
    // Same physical device: serials equal when both known, else models equal.
    bool sameDevice(const DeviceIdentity& other) const;
    // One line for logs and session.json: "zaber X-RSW60A s/n 12345 fw 7.25 on /dev/ttyUSB0".
    QString text() const;
};

} // namespace northseek::io

Q_DECLARE_METATYPE(northseek::io::DeviceState)
Q_DECLARE_METATYPE(northseek::io::DeviceIdentity)
