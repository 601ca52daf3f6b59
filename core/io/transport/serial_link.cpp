#include "core/io/transport/serial_link.h"

#include <QFileInfo>
#include <QSerialPortInfo>
#include <QTimer>
#include <algorithm>
#include <cmath>

namespace northseek::io {

SerialLink::SerialLink(const QString& path, const LinkSettings& settings, QObject* parent)
    : QObject(parent), path_(path), settings_(settings) {}

SerialLink::~SerialLink() {
    if (port_ && port_->isOpen())
        port_->close();
}

bool SerialLink::isOpen() const {
    return port_ && port_->isOpen();
}

void SerialLink::setState(DeviceState s, const QString& detail) {
    state_ = s;
    emit stateChanged(s, detail);
}

void SerialLink::open() {
    if (!retryTimer_) {
        retryTimer_ = new QTimer(this);
        retryTimer_->setSingleShot(true);
        connect(retryTimer_, &QTimer::timeout, this, &SerialLink::attempt);
        watchdogTimer_ = new QTimer(this);
        watchdogTimer_->setInterval(50);
        connect(watchdogTimer_, &QTimer::timeout, this, &SerialLink::checkWatchdog);
    }
    if (isOpen())
        return;
    wanted_ = true;
    attempts_ = 0;
    sinceLost_.start();
    setState(everOpened_ ? DeviceState::Reconnecting : DeviceState::Connecting,
             QStringLiteral("opening %1").arg(path_));
    attempt();
}

void SerialLink::close() {
    wanted_ = false;
    if (retryTimer_)
        retryTimer_->stop();
    if (watchdogTimer_)
        watchdogTimer_->stop();
    if (port_ && port_->isOpen())
        port_->close();
    setState(DeviceState::Disconnected, QStringLiteral("closed"));
}

// When the path has vanished (a USB adapter re-enumerated), look for the same adapter by its serial number.
QString SerialLink::resolvePath() const {
    if (QFileInfo::exists(path_) || usbSerial_.isEmpty())
        return path_;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts())
        if (info.serialNumber() == usbSerial_)
            return info.systemLocation();
    return path_;
}

void SerialLink::attempt() {
    if (!wanted_ || isOpen())
        return;
    if (!port_) {
        port_ = new QSerialPort(this);
        connect(port_, &QSerialPort::readyRead, this, &SerialLink::onReadyRead);
        connect(port_, &QSerialPort::errorOccurred, this, &SerialLink::onError);
    }
    const QString where = resolvePath();
    if (!QFileInfo::exists(where)) {
        scheduleRetry(QStringLiteral("%1 does not exist").arg(where));
        return;
    }
    port_->setPortName(QFileInfo(where).canonicalFilePath().isEmpty() ? where
                                                                      : QFileInfo(where).canonicalFilePath());
    handlingError_ = true; // errors while opening are reported below, not as a lost link
    const bool ok = port_->open(QIODevice::ReadWrite);
    if (!ok) {
        const QString why = port_->errorString();
        handlingError_ = false;
        port_->clearError();
        scheduleRetry(QStringLiteral("cannot open %1: %2").arg(where, why));
        return;
    }
    // Settings that a pty refuses ("Invalid argument" for parity, "Inappropriate ioctl" for DTR/RTS) are not
    // fatal: real adapters accept them, ptys ignore them (QT-NOTES.md).
    port_->setBaudRate(settings_.baud);
    port_->setDataBits(settings_.dataBits);
    port_->setParity(settings_.parity);
    port_->setStopBits(settings_.stopBits);
    port_->setFlowControl(settings_.flow);
    port_->clearError();
    handlingError_ = false;
    if (usbSerial_.isEmpty()) {
        const QSerialPortInfo info(*port_);
        usbSerial_ = info.serialNumber();
    }
    const bool reconnect = everOpened_;
    everOpened_ = true;
    attempts_ = 0;
    sinceData_.start();
    if (watchdog_s_ > 0)
        watchdogTimer_->start();
    emit opened(reconnect);
}

void SerialLink::scheduleRetry(const QString& why) {
    lastReason_ = why;
    if (!wanted_)
        return;
    const double waited = sinceLost_.isValid() ? sinceLost_.elapsed() / 1000.0 : 0.0;
    if (settings_.giveUpAfter_s > 0 && waited >= settings_.giveUpAfter_s) {
        fail(QStringLiteral("gave up after %1 s: %2").arg(waited, 0, 'f', 1).arg(why));
        return;
    }
    const double delay =
        std::min(settings_.reconnectMax_s, settings_.reconnectMin_s * std::pow(2.0, attempts_));
    ++attempts_;
    setState(everOpened_ ? DeviceState::Reconnecting : DeviceState::Connecting,
             QStringLiteral("%1; retry %2 in %3 s").arg(why).arg(attempts_).arg(delay, 0, 'f', 1));
    retryTimer_->start(std::max(1, int(std::lround(delay * 1000.0))));
}

void SerialLink::lose(const QString& reason) {
    if (!wanted_)
        return;
    if (watchdogTimer_)
        watchdogTimer_->stop();
    if (port_ && port_->isOpen())
        port_->close();
    if (port_)
        port_->clearError();
    if (!retryTimer_->isActive()) {
        sinceLost_.start();
        attempts_ = 0;
        emit lost(reason);
        if (wanted_) // a slot on lost() may have closed or failed the link
            scheduleRetry(reason);
    }
}

void SerialLink::fail(const QString& reason) {
    wanted_ = false;
    if (retryTimer_)
        retryTimer_->stop();
    if (watchdogTimer_)
        watchdogTimer_->stop();
    if (port_ && port_->isOpen())
        port_->close();
    setState(DeviceState::Failed, reason);
    emit failed(reason);
}

void SerialLink::onError(QSerialPort::SerialPortError e) {
    if (handlingError_ || e == QSerialPort::NoError)
        return;
    switch (e) {
    case QSerialPort::ReadError:
    case QSerialPort::ResourceError:
    case QSerialPort::DeviceNotFoundError:
    case QSerialPort::WriteError: {
        // Close at the first one: Qt 6.4.2 repeats ReadError ~500k times a second on a hung-up pty.
        handlingError_ = true;
        const QString why = port_->errorString();
        port_->clearError();
        lose(QStringLiteral("port error on %1: %2").arg(path_, why));
        handlingError_ = false;
        break;
    }
    default:
        port_->clearError(); // unsupported ioctl on a pty, timeouts: not a lost link
        break;
    }
}

void SerialLink::onReadyRead() {
    const QByteArray bytes = port_->readAll();
    if (bytes.isEmpty())
        return;
    sinceData_.start();
    emit dataReceived(bytes);
}

qint64 SerialLink::write(const QByteArray& bytes) {
    if (!isOpen())
        return -1;
    return port_->write(bytes);
}

void SerialLink::setWatchdog(double seconds) {
    watchdog_s_ = seconds;
    sinceData_.start();
    if (!watchdogTimer_)
        return;
    if (seconds > 0 && isOpen())
        watchdogTimer_->start();
    else
        watchdogTimer_->stop();
}

double SerialLink::secondsSinceData() const {
    return sinceData_.isValid() ? sinceData_.elapsed() / 1000.0 : 0.0;
}

void SerialLink::checkWatchdog() {
    if (watchdog_s_ <= 0 || !isOpen())
        return;
    const double quiet = secondsSinceData();
    if (quiet > watchdog_s_)
        lose(QStringLiteral("no data from %1 for %2 s").arg(path_).arg(quiet, 0, 'f', 2));
}

} // namespace northseek::io
