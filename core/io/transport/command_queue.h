#pragma once
// One command in flight at a time over a SerialLink, each with its own reply matcher and timeout: Zaber, GRBL
// and VectorNav all answer commands in order, interleaved with unsolicited lines (alerts, status, async
// data).
#include <QByteArray>
#include <QObject>
#include <QString>
#include <deque>
#include <functional>
#include <string_view>

class QTimer;

namespace northseek::io {

class SerialLink;

class CommandQueue : public QObject {
    Q_OBJECT
public:
    enum class Match { NotMine, More, Done }; // what a line means to the command in flight
    using OnLine = std::function<Match(std::string_view line)>;
    using OnFail = std::function<void(const QString& why)>;

    struct Command {
        QByteArray bytes;
        QString what; // for messages: "get limit.cycle.dist"
        OnLine onLine;
        OnFail onFail;
        double timeout_s = 2.0;
        bool optional = false; // a timeout fails just this command, not the link
    };

    explicit CommandQueue(SerialLink* link, QObject* parent = nullptr);

    void send(Command c);
    // Offers a received line to the command in flight; true when it took it.
    bool offer(std::string_view line);
    // Fails every queued command (link lost, device reset).
    void clear(const QString& why);
    bool idle() const { return !inFlight_ && queue_.empty(); }
    std::size_t size() const { return queue_.size() + (inFlight_ ? 1 : 0); }

signals:
    // A required command got no answer: the driver treats the link as lost.
    void timedOut(const QString& what, double seconds);

private:
    void sendNext();
    void onTimeout();

    SerialLink* link_;
    QTimer* timer_;
    std::deque<Command> queue_;
    Command current_;
    bool inFlight_ = false;
};

} // namespace northseek::io
