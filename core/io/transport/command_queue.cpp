#include "core/io/transport/command_queue.h"

#include "core/io/transport/serial_link.h"

#include <QTimer>
#include <cmath>

namespace northseek::io {

CommandQueue::CommandQueue(SerialLink* link, QObject* parent)
    : QObject(parent), link_(link), timer_(new QTimer(this)) {
    timer_->setSingleShot(true);
    connect(timer_, &QTimer::timeout, this, &CommandQueue::onTimeout);
}

void CommandQueue::send(Command c) {
    queue_.push_back(std::move(c));
    if (!inFlight_)
        sendNext();
}

void CommandQueue::sendNext() {
    while (!inFlight_ && !queue_.empty()) {
        current_ = std::move(queue_.front());
        queue_.pop_front();
        if (link_->write(current_.bytes) < 0) {
            auto fail = current_.onFail;
            if (fail)
                fail(QStringLiteral("port not open"));
            continue;
        }
        inFlight_ = true;
        timer_->start(std::max(1, int(std::lround(current_.timeout_s * 1000.0))));
    }
}

bool CommandQueue::offer(std::string_view line) {
    if (!inFlight_ || !current_.onLine)
        return false;
    const Match m = current_.onLine(line);
    if (m == Match::NotMine)
        return false;
    if (m == Match::Done) {
        timer_->stop();
        inFlight_ = false;
        current_ = Command();
        sendNext();
    } else {
        timer_->start(); // more lines belong to this answer: restart its clock
    }
    return true;
}

void CommandQueue::clear(const QString& why) {
    timer_->stop();
    std::deque<Command> failed;
    if (inFlight_)
        failed.push_back(std::move(current_));
    inFlight_ = false;
    current_ = Command();
    for (auto& c : queue_)
        failed.push_back(std::move(c));
    queue_.clear();
    for (auto& c : failed)
        if (c.onFail)
            c.onFail(why);
}

void CommandQueue::onTimeout() {
    if (!inFlight_)
        return;
    Command c = std::move(current_);
    current_ = Command();
    inFlight_ = false;
    const QString why =
        QStringLiteral("no reply to '%1' within %2 s").arg(c.what).arg(c.timeout_s, 0, 'f', 1);
    if (c.onFail)
        c.onFail(why);
    if (!c.optional)
        emit timedOut(c.what, c.timeout_s);
    sendNext();
}

} // namespace northseek::io
