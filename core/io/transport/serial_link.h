#pragma once
// One serial port with the behaviour real labs need: opened by path (ptys and symlinks included), a no-data
// watchdog, ReadError/ResourceError treated as a lost link (Qt 6.4.2 emits ReadError in a tight loop on a pty
// hang-up and leaves the port open: QT-NOTES.md), and reopening with exponential back-off until giveUpAfter.
// Lives in the driver's worker thread; the QSerialPort is created there, on the first open().
#include "core/io/device_state.h"

#include <QElapsedTimer>
#include <QObject>
#include <QSerialPort>
#include <QString>

class QTimer;

namespace northseek::io {

struct LinkSettings {
    qint32 baud = 115200;
    QSerialPort::DataBits dataBits = QSerialPort::Data8;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;
    QSerialPort::FlowControl flow = QSerialPort::NoFlowControl;
    double reconnectMin_s = 0.1;
    double reconnectMax_s = 2.0;
    double giveUpAfter_s = 60.0; // 0: forever
};

class SerialLink : public QObject {
    Q_OBJECT
public:
    SerialLink(const QString& path, const LinkSettings& settings, QObject* parent = nullptr);
    ~SerialLink() override;

    const QString& path() const { return path_; }
    bool isOpen() const;

    void open();  // first attempt now; failures retry with back-off (state Connecting / Reconnecting)
    void close(); // Disconnected; no more retries
    qint64 write(const QByteArray& bytes);

    // Declares the link lost (reply timeout, identity check failed late...): closes and schedules a reopen.
    void lose(const QString& reason);
    // Gives up for good (wrong device on the port, bad settings): Failed.
    void fail(const QString& reason);

    // No bytes for this long while armed = lost link. 0 disarms.
    void setWatchdog(double seconds);
    double secondsSinceData() const;

signals:
    void opened(bool reconnect); // the port is open; the driver identifies the device now
    void dataReceived(const QByteArray& bytes);
    void lost(const QString& reason); // link lost; a reopen is scheduled (or it failed: see failed)
    void failed(const QString& reason);
    void stateChanged(northseek::io::DeviceState state, const QString& detail);

private:
    void attempt();
    void scheduleRetry(const QString& why);
    void onError(QSerialPort::SerialPortError e);
    void onReadyRead();
    void checkWatchdog();
    void setState(DeviceState s, const QString& detail);
    QString resolvePath() const;

    QString path_;
    LinkSettings settings_;
    QSerialPort* port_ = nullptr;
    QTimer* retryTimer_ = nullptr;
    QTimer* watchdogTimer_ = nullptr;
    QElapsedTimer sinceData_;
    QElapsedTimer sinceLost_;
    double watchdog_s_ = 0.0;
    int attempts_ = 0;
    bool wanted_ = false;
    bool everOpened_ = false;
    bool handlingError_ = false;
    QString usbSerial_;
    QString lastReason_;
    DeviceState state_ = DeviceState::Disconnected;
};

} // namespace northseek::io
