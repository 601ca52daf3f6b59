#include "core/io/devices.h"

#include <QSerialPortInfo>

namespace northseek::io {

QStringList turntableProtocols() {
    return {QStringLiteral("zaber"), QStringLiteral("grbl")};
}
QStringList gyroProtocols() {
    return {QStringLiteral("gyr"), QStringLiteral("vectornav"), QStringLiteral("csv"),
            QStringLiteral("murata")};
}

namespace {
bool checkArgs(const QString& kind, const QString& protocol, const QStringList& known,
               const QString& portPath, QString* error) {
    if (!known.contains(protocol)) {
        if (error)
            *error = QStringLiteral("unknown %1 protocol \"%2\" (expected %3)")
                         .arg(kind, protocol, known.join(u'|'));
        return false;
    }
    if (portPath.trimmed().isEmpty()) {
        if (error)
            *error = QStringLiteral("no %1 port given").arg(kind);
        return false;
    }
    return true;
}
} // namespace

std::unique_ptr<Turntable> makeTurntable(const QString& protocol, const QString& portPath,
                                         const TurntableSettings& settings, QString* error) {
    Q_UNUSED(settings);
    if (!checkArgs(QStringLiteral("turntable"), protocol, turntableProtocols(), portPath, error))
        return nullptr;
    // Drivers land in the next commits (issue #6); until then the factory says so instead of crashing.
    if (error)
        *error = QStringLiteral("turntable driver \"%1\" not in this build yet").arg(protocol);
    return nullptr;
}

std::unique_ptr<GyroSource> makeGyroSource(const QString& protocol, const QString& portPath,
                                           const GyroSettings& settings, QString* error) {
    Q_UNUSED(settings);
    if (!checkArgs(QStringLiteral("gyro"), protocol, gyroProtocols(), portPath, error))
        return nullptr;
    if (error)
        *error = QStringLiteral("gyro driver \"%1\" not in this build yet").arg(protocol);
    return nullptr;
}

QVector<PortInfo> availablePorts() {
    QVector<PortInfo> out;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        PortInfo p;
        p.path = info.systemLocation();
        QString desc = info.description();
        if (!info.manufacturer().isEmpty())
            desc += QStringLiteral(" (%1)").arg(info.manufacturer());
        if (!info.serialNumber().isEmpty())
            desc += QStringLiteral(" s/n %1").arg(info.serialNumber());
        p.description = desc.trimmed();
        p.serialNumber = info.serialNumber();
        p.vendorId = info.hasVendorIdentifier() ? info.vendorIdentifier() : 0;
        p.productId = info.hasProductIdentifier() ? info.productIdentifier() : 0;
        out.push_back(p);
    }
    return out;
}

} // namespace northseek::io
